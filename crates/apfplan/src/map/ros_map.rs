//! The ROS map_server format: a YAML file of metadata (`image`, `resolution`,
//! `origin: [x, y, yaw]`, `negate`, `occupied_thresh`, `free_thresh`, `mode`) beside an image.
//! The pixel rules are those of map_server's `image_loader.cpp`:
//!
//! - v = mean of the colour channels (in `trinary` mode, or without alpha, of ALL channels,
//!   alpha included — map_server's quirk); with `negate`, v = 255 − v;
//! - `trinary` / `scale`: occ = (255 − v) / 255; occ > occupied_thresh → occupied,
//!   occ < free_thresh → free, otherwise unknown (in `scale` mode an intermediate cost, also
//!   unknown for a boolean grid; a transparent pixel in `scale` mode is unknown);
//! - `raw`: v is the cell value itself, 0..=100 percent (occupied above
//!   100·occupied_thresh, free below 100·free_thresh), anything above 100 (255 = −1) unknown.
//!
//! Unknown cells are occupied unless the scenario says `unknown: free`.

use super::{DecodedImage, MapError};
use crate::geometry::{Vec2, COORDINATE_LIMIT};
use crate::yaml::from_yaml_schema;
use crate::yaml::kind::{Kind, Schema, Val};
use crate::yaml::Spanned;
use serde::Deserialize;

/// `mode:` of a map_server YAML.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RosMode {
    Trinary,
    Scale,
    Raw,
}

/// The metadata of a map_server YAML file.
#[derive(Clone, Debug, PartialEq)]
pub struct RosMapMeta {
    /// The image path as written (relative to the YAML file's directory unless absolute).
    pub image: String,
    pub resolution: f64,
    pub origin: Vec2,
    pub yaw: f64,
    pub negate: bool,
    pub occupied_thresh: f64,
    pub free_thresh: f64,
    pub mode: RosMode,
    /// Line of `image:` (for errors about the image).
    pub image_line: u64,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum Flag {
    Bool(bool),
    Int(i64),
}

/// The file's keys (others are ignored). The derived `Deserialize` is the schema reader's
/// oracle in the tests below.
#[derive(Debug, Deserialize)]
struct RosYaml {
    image: Spanned<String>,
    resolution: Spanned<f64>,
    origin: Spanned<Vec<f64>>,
    #[serde(default)]
    negate: Option<Spanned<Flag>>,
    occupied_thresh: Spanned<f64>,
    free_thresh: Spanned<f64>,
    #[serde(default)]
    mode: Option<Spanned<String>>,
}

// Read by the schema reader (crate::yaml::kind): the same fields and defaults.
crate::schema_struct!(RosYaml (allow_unknown) {
    image: Spanned<String> = req,
    resolution: Spanned<f64> = req,
    origin: Spanned<Vec<f64>> = req,
    negate: Option<Spanned<Flag>> = def,
    occupied_thresh: Spanned<f64> = req,
    free_thresh: Spanned<f64> = req,
    mode: Option<Spanned<String>> = def,
});

impl Schema for Flag {
    const KIND: &'static Kind = &Kind::Flag;
    fn from_val(v: Val) -> Self {
        match v {
            Val::Bool(b) => Flag::Bool(b),
            Val::I64(x) => Flag::Int(x),
            v => unreachable!("a flag: {v:?}"),
        }
    }
}

/// Smallest cell size accepted: below it coordinates lose their meaning in f64 (squared
/// distances of a few cells underflow).
pub const MIN_RESOLUTION: f64 = 1e-6;
/// Largest cell size accepted (with the ±1e12 coordinate limit of scenarios).
pub const MAX_RESOLUTION: f64 = 1e9;

/// Parse and check the metadata of a map_server YAML file.
pub fn parse_ros_yaml(text: &str) -> Result<RosMapMeta, MapError> {
    let y: RosYaml = from_yaml_schema(text).map_err(|e| MapError::new(e.line.unwrap_or(0), e.path, e.message))?;
    let line = |s: &Spanned<f64>| s.referenced.line();
    let res = y.resolution.value;
    if !(res.is_finite() && (MIN_RESOLUTION..=MAX_RESOLUTION).contains(&res)) {
        return Err(MapError::new(
            line(&y.resolution),
            "resolution",
            format!("must be in [{MIN_RESOLUTION:e}, {MAX_RESOLUTION:e}] (metres per cell), got {}", crate::yaml::show_number(res)),
        ));
    }
    let o = &y.origin.value;
    if o.len() != 3 {
        return Err(MapError::new(y.origin.referenced.line(), "origin", format!("must be [x, y, yaw]: three numbers, got {}", o.len())));
    }
    if o.iter().any(|v| !v.is_finite() || v.abs() > COORDINATE_LIMIT) {
        return Err(MapError::new(y.origin.referenced.line(), "origin", format!("must be [x, y, yaw] with finite numbers (within ±{COORDINATE_LIMIT:e})")));
    }
    for (name, s) in [("occupied_thresh", &y.occupied_thresh), ("free_thresh", &y.free_thresh)] {
        let v = s.value;
        if !(0.0..=1.0).contains(&v) {
            return Err(MapError::new(line(s), name, format!("must be in [0, 1], got {v}")));
        }
    }
    if y.free_thresh.value > y.occupied_thresh.value {
        return Err(MapError::new(
            line(&y.free_thresh),
            "free_thresh",
            format!("must not exceed occupied_thresh ({}), got {}", y.occupied_thresh.value, y.free_thresh.value),
        ));
    }
    let negate = match &y.negate {
        None => false,
        Some(s) => match s.value {
            Flag::Bool(b) => b,
            Flag::Int(0) => false,
            Flag::Int(1) => true,
            Flag::Int(v) => return Err(MapError::new(s.referenced.line(), "negate", format!("must be 0 or 1, got {v}"))),
        },
    };
    let mode = match &y.mode {
        None => RosMode::Trinary,
        Some(s) => match s.value.as_str() {
            "trinary" => RosMode::Trinary,
            "scale" => RosMode::Scale,
            "raw" => RosMode::Raw,
            other => return Err(MapError::new(s.referenced.line(), "mode", format!("unknown mode `{other}`; expected one of trinary, scale, raw"))),
        },
    };
    if y.image.value.trim().is_empty() {
        return Err(MapError::new(y.image.referenced.line(), "image", "must name an image file"));
    }
    Ok(RosMapMeta {
        image: y.image.value.clone(),
        resolution: res,
        origin: Vec2::new(o[0], o[1]),
        yaw: o[2],
        negate,
        occupied_thresh: y.occupied_thresh.value,
        free_thresh: y.free_thresh.value,
        mode,
        image_line: y.image.referenced.line(),
    })
}

/// Occupancy of every pixel (top row first) by map_server's rules; unknown pixels are
/// occupied unless `unknown_free`.
pub fn ros_occupancy(meta: &RosMapMeta, img: &DecodedImage, unknown_free: bool) -> Vec<bool> {
    let n = img.channels;
    let avg = if meta.mode == RosMode::Trinary || !img.has_alpha { n } else { n - 1 };
    let unknown = !unknown_free;
    img.data
        .chunks_exact(n)
        .map(|px| {
            let sum: u32 = px[..avg].iter().map(|&c| u32::from(c)).sum();
            let mut v = f64::from(sum) / avg as f64;
            if meta.negate {
                v = 255.0 - v;
            }
            if meta.mode == RosMode::Raw {
                // map_server stores the (truncated) value itself as the cell's occupancy.
                let value = v as u32;
                if value > 100 {
                    return unknown;
                }
                let occ = f64::from(value) / 100.0;
                return if occ > meta.occupied_thresh {
                    true
                } else if occ < meta.free_thresh {
                    false
                } else {
                    unknown
                };
            }
            let occ = (255.0 - v) / 255.0;
            if occ > meta.occupied_thresh {
                true
            } else if occ < meta.free_thresh {
                false
            } else {
                unknown // trinary: unknown; scale: a cost between the thresholds
            }
        })
        .collect()
}

#[cfg(test)]
mod reader_oracle {
    //! The schema reader against the derived `Deserialize` (through serde_path_to_error):
    //! the same value or the same error on every one-value mutation of a map_server file.
    use super::RosYaml;
    use crate::yaml::{from_yaml_schema, from_yaml_str};

    const FILE: &str = "image: office.pgm\nresolution: 0.05\norigin: [-1.0, -0.5, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";

    fn same(text: &str) {
        let old = from_yaml_str::<RosYaml>(text);
        let new = from_yaml_schema::<RosYaml>(text);
        match (&old, &new) {
            (Ok(a), Ok(b)) => assert_eq!(format!("{a:?}"), format!("{b:?}"), "{text}"),
            (Err(a), Err(b)) => assert_eq!(a, b, "{text}"),
            _ => panic!("one reader failed:\n{text}\nold {old:?}\nnew {new:?}"),
        }
    }

    #[test]
    fn every_one_value_mutation_reads_the_same() {
        let tokens = [
            "x",
            "'1'",
            "1",
            "-1",
            "2",
            "1.5",
            "true",
            "false",
            "null",
            "",
            "[]",
            "[1, 2, 3]",
            "[1, x]",
            "{a: 1}",
            "9223372036854775808",
            "-9223372036854775809",
            "!t 1",
            "*nope",
            "[1",
            "{a: [1, {b: 2}]}",
        ];
        same(FILE);
        let lines: Vec<&str> = FILE.lines().collect();
        for i in 0..lines.len() {
            let (head, _) = lines[i].split_once(": ").unwrap();
            for t in tokens {
                let mut l = lines.clone();
                let new = format!("{head}: {t}");
                l[i] = &new;
                same(&l.join("\n"));
            }
            for key in ["bogus", "1", "true", "[a]", "image", "negate"] {
                let mut l = lines.clone();
                let new = format!("{key}: 1");
                l[i] = &new;
                same(&l.join("\n"));
                l.insert(i, &new);
                same(&l.join("\n"));
            }
            let mut l = lines.clone();
            l.remove(i);
            same(&l.join("\n"));
        }
        for text in ["", "~", "[1, 2]", "x", "{}", "[image.pgm, 1, [0, 0, 0], 0, 0.5, 0.1]", "[image.pgm, 1]"] {
            same(text);
        }
    }
}
