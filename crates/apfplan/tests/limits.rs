//! Input limits in apfplan's words: large scenarios load, alias bombs and oversized input
//! are refused with a one-line message naming the limit (no parser Debug structs), `version`
//! errors have their line, and the map readers refuse corrupt or oversized images before
//! allocating for them.

use apfplan::map::{decode_image, parse_movingai_map};
use apfplan::scenario::{from_yaml_str, MemoryFiles};
use apfplan::Scenario;

fn err(text: &str) -> String {
    Scenario::from_text(text).expect_err("should fail").to_string()
}

/// No Rust Debug output (`Name { field: … }`) and one line.
#[track_caller]
fn assert_human(msg: &str) {
    assert!(!msg.contains('\n'), "more than one line: {msg}");
    assert!(!msg.contains(" { ") && !msg.contains("Some(") && !msg.contains("budget breached"), "a Debug struct: {msg}");
}

fn many_obstacles(n: usize) -> String {
    let mut text =
        String::from("version: 1\nworkspace: {bounds: [[0, 0], [10000, 10000]]}\nrobot: {start: [1, 1], goal: [9999, 9999], radius: 0.1}\nobstacles:\n");
    for i in 0..n {
        let (x, y) = (5.0 + (i % 170) as f64 * 58.0, 5.0 + (i / 170) as f64 * 55.0);
        text.push_str(&format!("  - {{shape: circle, center: [{x}, {y}], radius: 1}}\n"));
    }
    text
}

#[test]
fn a_scenario_of_30000_obstacles_loads() {
    let sc = Scenario::from_text(&many_obstacles(30_000)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(sc.world.obstacles.len(), 30_000);
}

#[test]
fn an_alias_bomb_is_refused_as_too_many_alias_expansions() {
    // Nine levels of ten aliases each: 10⁹ strings once expanded.
    let mut text = String::from("version: 1\nrobot: {start: [1, 1], goal: [2, 2]}\nx0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n");
    for k in 1..10 {
        let p = k - 1;
        text.push_str(&format!("x{k}: &a{k} [*a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}]\n"));
    }
    let e = from_yaml_str::<serde_json::Value>(&text).expect_err("an alias bomb");
    let msg = e.to_string();
    assert!(msg.contains("too many alias expansions"), "{msg}");
    assert!(msg.contains("the limit is"), "{msg}");
    assert_human(&msg);
    // Through the schema it fails at the first unknown key, in plain words too.
    assert_human(&err(&text));
}

#[test]
fn a_few_aliases_are_fine() {
    let text = "version: 1\nworkspace: {bounds: [[0, 0], [100, 100]]}\nrobot: {start: [1, 1], goal: [90, 90], radius: 0.5}\nobstacles:\n  - &o {shape: circle, center: [50, 50], radius: 5}\n  - *o\n";
    assert_eq!(Scenario::from_text(text).unwrap().world.obstacles.len(), 2);
}

#[test]
fn too_deep_nesting_names_the_limit() {
    let text = format!("version: 1\nrobot: {{start: [1, 1], goal: [2, 2]}}\nworkspace: {{bounds: {}{}}}\n", "[".repeat(200), "]".repeat(200));
    let msg = from_yaml_str::<serde_json::Value>(&text).expect_err("too deep").to_string();
    assert!(msg.contains("nested too deeply: depth 65, the limit is 64"), "{msg}");
    assert_human(&msg);
    assert_human(&err(&text));
}

#[test]
fn oversized_text_is_refused_with_the_limit() {
    // Over 256 MiB of text (one long comment): refused before parsing.
    let mut text = String::with_capacity(apfplan::scenario::MAX_TEXT_BYTES + 64);
    text.push_str("version: 1\n# ");
    text.extend(std::iter::repeat_n('x', apfplan::scenario::MAX_TEXT_BYTES));
    let msg = err(&text);
    assert!(msg.starts_with("scenario too large: "), "{msg}");
    assert!(msg.contains("the limit is 268435456 bytes (256 MiB)"), "{msg}");
    assert_human(&msg);
}

#[test]
fn an_unsupported_version_has_its_line() {
    let text = "# a comment\nversion: 2\nrobot: {start: [1, 1], goal: [2, 2]}\nworkspace: {bounds: [[0, 0], [10, 10]]}\n";
    assert_eq!(err(text), "line 2: version: unsupported version 2 (this apfplan reads version 1)");
    let json = r#"{"version": 7, "robot": {"start": [1, 1], "goal": [2, 2]}, "workspace": {"bounds": [[0, 0], [10, 10]]}}"#;
    assert_eq!(err(json), "line 1: version: unsupported version 7 (this apfplan reads version 1)");
}

// ------------------------------------------------------------------------------------------
// Map readers
// ------------------------------------------------------------------------------------------

fn png_bytes(w: u32, h: u32, data: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Grayscale);
        enc.set_depth(png::BitDepth::Eight);
        let mut wr = enc.write_header().unwrap();
        wr.write_image_data(data).unwrap();
    }
    out
}

#[test]
fn a_corrupt_png_gives_a_one_line_message() {
    let good = png_bytes(4, 3, &[0, 255, 0, 255, 10, 20, 30, 40, 200, 100, 50, 0]);
    assert!(decode_image(&good).is_ok());
    // A flipped byte in the image data (CRC mismatch), a truncation, a bad header.
    let mut crc = good.clone();
    let n = crc.len();
    crc[n - 20] ^= 0x55;
    let mut header = good.clone();
    header[16..20].copy_from_slice(&0u32.to_be_bytes()); // width 0
    for bytes in [crc, good[..good.len() - 15].to_vec(), good[..30].to_vec(), header] {
        let msg = decode_image(&bytes).expect_err("corrupt").message;
        assert!(msg.starts_with("bad PNG: ") || msg.contains("PNG"), "{msg}");
        assert_human(&msg);
    }
}

#[test]
fn an_image_declaring_a_huge_size_is_refused_before_allocating() {
    // The header says 11000 x 11000 (within the cell limit) but there are no pixels.
    let pgm = b"P5 11000 11000 255\n\x00\x01".to_vec();
    let msg = decode_image(&pgm).expect_err("truncated").message;
    assert!(msg.contains("truncated"), "{msg}");
    let pgm = b"P2 11000 11000 255\n0 1 2".to_vec();
    let msg = decode_image(&pgm).expect_err("truncated").message;
    assert!(msg.contains("fewer than"), "{msg}");
    // A PNG whose header declares far more pixels than its data can hold.
    let mut big = png_bytes(1, 1, &[0]);
    big[16..20].copy_from_slice(&11000u32.to_be_bytes());
    big[20..24].copy_from_slice(&11000u32.to_be_bytes());
    // The IHDR's CRC made valid again, so the decoder reads the header and the size guard,
    // not the checksum, is what refuses the file.
    let crc = crc32(&big[12..29]);
    big[29..33].copy_from_slice(&crc.to_be_bytes());
    let msg = decode_image(&big).expect_err("too large for its data").message;
    assert!(msg.contains("declares 11000 x 11000 pixels, more than its") && msg.contains("bytes can hold"), "{msg}");
    assert_human(&msg);
    // Above the cell limit: refused with the limit.
    let msg = decode_image(b"P5 40000 40000 255\n").expect_err("too large").message;
    assert!(msg.contains("too large") && msg.contains("at most"), "{msg}");
}

#[test]
fn a_movingai_map_declaring_a_huge_size_without_rows_is_refused() {
    let e = parse_movingai_map("type octile\nheight 11000\nwidth 11000\nmap\n....\n", 1.0, apfplan::geometry::Vec2::ZERO).expect_err("rows");
    let msg = e.to_string();
    assert!(msg.contains("row 0 has 4 cells, expected 11000"), "{msg}");
}

#[test]
fn an_inline_map_too_large_names_the_limit() {
    // What a 30000 x 30000 GridMap from numpy becomes: rows of 30000 cells. 600 rows are
    // enough to be over the side limit without building the whole text.
    let row = ".".repeat(40_000);
    let rows: Vec<String> = (0..3).map(|_| format!("'{row}'")).collect();
    let text = format!("version: 1\nrobot: {{start: [1, 1], goal: [2, 2]}}\nmap: {{rows: [{}]}}\n", rows.join(", "));
    let msg = err(&text);
    assert!(msg.contains("32768"), "{msg}");
    assert_human(&msg);
    // And a map file that refers to a corrupt image.
    let fs = MemoryFiles(
        [
            ("m.yaml".to_string(), b"image: m.png\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n".to_vec()),
            ("m.png".to_string(), b"\x89PNG\r\n\x1a\nxxxx".to_vec()),
        ]
        .into_iter()
        .collect(),
    );
    let e = Scenario::from_text_with("version: 1\nrobot: {start: [1, 1], goal: [2, 2]}\nmap: {file: m.yaml}\n", &fs).expect_err("corrupt");
    assert_human(&e.to_string());
}

/// CRC-32 (ISO-HDLC, PNG's chunk checksum), bit by bit: tests only.
fn crc32(bytes: &[u8]) -> u32 {
    let mut c = !0u32;
    for &b in bytes {
        c ^= u32::from(b);
        for _ in 0..8 {
            c = if c & 1 != 0 { 0xEDB8_8320 ^ (c >> 1) } else { c >> 1 };
        }
    }
    !c
}
