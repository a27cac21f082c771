//! Decoding map images from bytes: PGM (P2 ASCII, P5 binary; 8 or 16 bits) by hand, PNG
//! (grey, grey + alpha, RGB, RGBA, palette, any bit depth) with the `png` crate. The result
//! has 8 bits per channel, rows top first (image order).

use super::occupancy_grid::MAX_CELLS;
use super::MapError;

/// An 8-bit image with 1 (grey), 2 (grey, alpha), 3 (RGB) or 4 (RGBA) channels.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DecodedImage {
    pub width: usize,
    pub height: usize,
    pub channels: usize,
    /// Whether the last channel is alpha.
    pub has_alpha: bool,
    /// `height` rows of `width · channels` bytes, top row first.
    pub data: Vec<u8>,
}

/// Decode a PGM or PNG image (told apart by their signatures).
pub fn decode_image(bytes: &[u8]) -> Result<DecodedImage, MapError> {
    decode(bytes).map_err(|message| MapError::new(0, "", message))
}

fn decode(bytes: &[u8]) -> Result<DecodedImage, String> {
    if bytes.starts_with(b"\x89PNG") {
        decode_png(bytes)
    } else if bytes.starts_with(b"P5") || bytes.starts_with(b"P2") {
        decode_pgm(bytes)
    } else {
        Err("not a PGM (P2/P5) or PNG image".to_string())
    }
}

fn check_size(width: usize, height: usize) -> Result<(), String> {
    if width == 0 || height == 0 {
        return Err(format!("the image is empty ({width} x {height})"));
    }
    if width.saturating_mul(height) > MAX_CELLS {
        return Err(format!("the image is too large ({width} x {height} pixels; at most {MAX_CELLS})"));
    }
    Ok(())
}

/// A PNG decoding error in one human line (the `png` crate's format errors show a chunk's
/// type as a Debug struct).
fn png_message(e: png::DecodingError) -> String {
    use png::DecodingError as E;
    match e {
        E::IoError(e) if e.kind() == std::io::ErrorKind::UnexpectedEof => "bad PNG: the file is truncated".to_string(),
        E::IoError(e) => format!("bad PNG: {e}"),
        E::LimitsExceeded => "the PNG is too large".to_string(),
        E::Parameter(p) => format!("bad PNG: {p}"),
        E::Format(f) => {
            // The chunk type shows as `ChunkType { type: IDAT, critical: true, … }`: keep `IDAT`.
            let mut text = f.to_string();
            while let Some(i) = text.find("ChunkType { type: ") {
                let rest = &text[i + "ChunkType { type: ".len()..];
                let name = rest.split([',', ' ', '}']).next().unwrap_or("").to_string();
                let end = text[i..].find('}').map_or(text.len(), |j| i + j + 1);
                text.replace_range(i..end, &name);
            }
            format!("bad PNG: {}", text.trim_end_matches('.'))
        }
    }
}

fn decode_png(bytes: &[u8]) -> Result<DecodedImage, String> {
    use png::{ColorType, Transformations};
    let mut decoder = png::Decoder::new_with_limits(std::io::Cursor::new(bytes), png::Limits { bytes: 4 * MAX_CELLS + (1 << 20) });
    decoder.set_transformations(Transformations::EXPAND | Transformations::STRIP_16);
    let mut reader = decoder.read_info().map_err(png_message)?;
    let (w, h) = reader.info().size();
    check_size(w as usize, h as usize)?;
    let size = reader.output_buffer_size().ok_or("the PNG is too large")?;
    // Deflate expands at most about 1032:1, so a header declaring more pixels than the file
    // can hold is refused before its buffer is allocated.
    if size / 1032 > bytes.len() + 1024 {
        return Err(format!("bad PNG: the header declares {w} x {h} pixels, more than its {} bytes can hold", bytes.len()));
    }
    let mut buf = vec![0u8; size];
    let info = reader.next_frame(&mut buf).map_err(png_message)?;
    let (channels, has_alpha) = match info.color_type {
        ColorType::Grayscale => (1, false),
        ColorType::GrayscaleAlpha => (2, true),
        ColorType::Rgb => (3, false),
        ColorType::Rgba => (4, true),
        ColorType::Indexed => return Err("PNG palette was not expanded".to_string()),
    };
    let (w, h) = (info.width as usize, info.height as usize);
    let row = w * channels;
    let mut data = Vec::with_capacity(row * h);
    for y in 0..h {
        let start = y * info.line_size;
        data.extend_from_slice(buf.get(start..start + row).ok_or("truncated PNG")?);
    }
    Ok(DecodedImage { width: w, height: h, channels, has_alpha, data })
}

/// PGM header tokens: magic, width, height, maxval (comments `#` to the end of a line).
fn decode_pgm(bytes: &[u8]) -> Result<DecodedImage, String> {
    let ascii = bytes[1] == b'2';
    let mut pos = 2;
    let mut fields = [0u64; 3];
    for (k, field) in fields.iter_mut().enumerate() {
        // skip whitespace and comments
        loop {
            match bytes.get(pos) {
                Some(c) if c.is_ascii_whitespace() => pos += 1,
                Some(b'#') => {
                    while bytes.get(pos).is_some_and(|&c| c != b'\n') {
                        pos += 1;
                    }
                }
                _ => break,
            }
        }
        let start = pos;
        while bytes.get(pos).is_some_and(u8::is_ascii_digit) {
            pos += 1;
        }
        let name = ["width", "height", "maxval"][k];
        let text = core::str::from_utf8(&bytes[start..pos]).unwrap_or("");
        *field = text.parse().map_err(|_| format!("bad PGM header: expected the {name}"))?;
    }
    let [w, h, maxval] = fields;
    if maxval == 0 || maxval > 65535 {
        return Err(format!("bad PGM header: maxval must be 1 to 65535, got {maxval}"));
    }
    let (w, h) = (usize::try_from(w).unwrap_or(usize::MAX), usize::try_from(h).unwrap_or(usize::MAX));
    check_size(w, h)?;
    let n = w * h;
    let bpp = if maxval < 256 { 1 } else { 2 };
    // Enough pixel data for the declared size, checked before allocating for it: P5 has
    // `bpp` bytes a sample, P2 at least two (a digit and a separator, but the last).
    let available = bytes.len().saturating_sub(pos + 1);
    if !ascii && available < n * bpp {
        return Err(format!("the PGM is truncated: expected {} bytes of pixels, got {available}", n * bpp));
    }
    if ascii && available < 2 * n - 1 {
        return Err(format!("the PGM has fewer than {n} samples"));
    }
    let scale = |v: u64| -> Result<u8, String> {
        if v > maxval {
            return Err(format!("a PGM sample ({v}) exceeds maxval {maxval}"));
        }
        Ok(((v * 255 + maxval / 2) / maxval) as u8)
    };
    let mut data = Vec::with_capacity(n);
    if ascii {
        let text = core::str::from_utf8(&bytes[pos..]).map_err(|_| "a P2 PGM must be ASCII".to_string())?;
        let mut tokens = text.lines().map(|l| l.split('#').next().unwrap_or("")).flat_map(str::split_ascii_whitespace);
        for _ in 0..n {
            let t = tokens.next().ok_or_else(|| format!("the PGM has fewer than {n} samples"))?;
            data.push(scale(t.parse().map_err(|_| format!("bad PGM sample `{t}`"))?)?);
        }
    } else {
        // exactly one whitespace byte after maxval
        pos += 1;
        let body = bytes
            .get(pos..pos + n * bpp)
            .ok_or_else(|| format!("the PGM is truncated: expected {} bytes of pixels, got {}", n * bpp, bytes.len().saturating_sub(pos)))?;
        if bpp == 1 {
            for &b in body {
                data.push(scale(u64::from(b))?);
            }
        } else {
            for c in body.chunks_exact(2) {
                data.push(scale(u64::from(u16::from_be_bytes([c[0], c[1]])))?);
            }
        }
    }
    Ok(DecodedImage { width: w, height: h, channels: 1, has_alpha: false, data })
}
