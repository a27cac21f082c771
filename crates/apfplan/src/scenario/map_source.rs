//! Loading the `map:` section: the file-reading callback the core is given (it reads no files
//! itself), format detection, and the grid built from a ROS map_server YAML and its image, a
//! MovingAI `.map`, or inline rows. Errors inside a map file name that file and its line.

use super::schema::{MapSpec, UnknownCells};
use super::ScenarioError;
use crate::geometry::Vec2;
use crate::map::{decode_image, parse_movingai_map, parse_ros_yaml, ros_occupancy, MapError, OccupancyGrid, MAX_RESOLUTION, MIN_RESOLUTION};
use std::collections::BTreeMap;

/// Reads the files a scenario refers to (map files, map images). Paths are as written in the
/// scenario (relative to its directory) or, for a ROS image, joined to the map YAML's
/// directory with `/`.
pub trait FileSource {
    fn read(&self, path: &str) -> Result<Vec<u8>, String>;
    /// How `path` is shown in messages (default: as given).
    fn display(&self, path: &str) -> String {
        path.to_string()
    }
}

/// No files: a scenario with a `map: {file: ...}` is an error.
pub struct NoFiles;

impl FileSource for NoFiles {
    fn read(&self, _path: &str) -> Result<Vec<u8>, String> {
        Err("map files cannot be read here (load the scenario with a file source)".to_string())
    }
}

/// Files held in memory, by path (tests, the browser).
#[derive(Clone, Debug, Default)]
pub struct MemoryFiles(pub BTreeMap<String, Vec<u8>>);

impl FileSource for MemoryFiles {
    fn read(&self, path: &str) -> Result<Vec<u8>, String> {
        self.0.get(path).cloned().ok_or_else(|| "no such file".to_string())
    }
}

/// `image` of a map YAML at `yaml_path`, as a path for the file source: absolute paths as
/// written, relative ones joined to the YAML's directory.
pub fn join_relative(yaml_path: &str, image: &str) -> String {
    let absolute = image.starts_with('/') || image.starts_with('\\') || image.as_bytes().get(1) == Some(&b':');
    if absolute {
        return image.to_string();
    }
    match yaml_path.rfind(['/', '\\']) {
        Some(k) => format!("{}/{}", &yaml_path[..k], image),
        None => image.to_string(),
    }
}

fn map_error(file: &str, e: MapError) -> ScenarioError {
    ScenarioError::new(e.key, e.message).at_line(e.line).in_file(file)
}

/// Which format a map file is in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapFormat {
    Ros,
    MovingAi,
}

/// The format of a map file: by suffix (`.yaml`/`.yml` ROS, `.map` MovingAI), else by content.
pub fn map_format(path: &str, bytes: &[u8]) -> MapFormat {
    let lower = path.to_ascii_lowercase();
    if lower.ends_with(".map") {
        MapFormat::MovingAi
    } else if lower.ends_with(".yaml") || lower.ends_with(".yml") {
        MapFormat::Ros
    } else if bytes.starts_with(b"type ") {
        MapFormat::MovingAi
    } else {
        MapFormat::Ros
    }
}

fn text<'a>(file: &str, bytes: &'a [u8]) -> Result<&'a str, ScenarioError> {
    core::str::from_utf8(bytes).map_err(|_| ScenarioError::new("", "is not UTF-8 text").in_file(file))
}

/// Build the grid of a `map:` section (errors in the section itself carry `line`).
pub fn load_grid(spec: &MapSpec, line: u64, files: &dyn FileSource) -> Result<OccupancyGrid, ScenarioError> {
    let at = |path: &str, msg: String| ScenarioError::new(path, msg).at_line(line);
    let resolution = match spec.resolution {
        Some(r) if !(r.is_finite() && (MIN_RESOLUTION..=MAX_RESOLUTION).contains(&r)) => {
            return Err(at(
                "map.resolution",
                format!(
                    "must be in [{:e}, {:e}] (world units per cell), got {}",
                    crate::map::MIN_RESOLUTION,
                    crate::map::MAX_RESOLUTION,
                    super::show_number(r)
                ),
            ))
        }
        Some(r) => r,
        None => 1.0,
    };
    let origin = match spec.origin {
        Some(o) if !(o[0].is_finite() && o[1].is_finite() && o[0].abs() <= 1e12 && o[1].abs() <= 1e12) => {
            return Err(at("map.origin", "must be finite (within ±1e12)".to_string()))
        }
        Some(o) => Vec2::from(o),
        None => Vec2::ZERO,
    };
    let unknown_free = spec.unknown == Some(UnknownCells::Free);
    match (&spec.file, &spec.rows) {
        (Some(_), Some(_)) => Err(at("map", "give either `file` or `rows`, not both".to_string())),
        (None, None) => Err(at("map", "needs `file` (a ROS map YAML or a MovingAI .map) or `rows`".to_string())),
        (None, Some(rows)) => {
            let h = rows.len();
            let w = rows.first().map_or(0, |r| r.len());
            let mut body = format!("type octile\nheight {h}\nwidth {w}\nmap\n");
            for r in rows {
                body.push_str(r);
                body.push('\n');
            }
            parse_movingai_map(&body, resolution, origin).map_err(|e| {
                let msg = if e.line > 4 { format!("rows[{}]: {}", e.line - 5, e.message) } else { e.message };
                at("map.rows", msg)
            })
        }
        (Some(file), None) => {
            let shown = files.display(file);
            let bytes = files.read(file).map_err(|e| at("map.file", format!("cannot read {shown}: {e}")))?;
            // An image given where its ROS YAML belongs: say so, at the scenario's line.
            let lower = file.to_ascii_lowercase();
            let named_map = [".yaml", ".yml", ".map"].iter().any(|x| lower.ends_with(x));
            if !named_map && (bytes.starts_with(b"\x89PNG") || (bytes.len() > 1 && bytes[0] == b'P' && (b'1'..=b'6').contains(&bytes[1]))) {
                return Err(at("map.file", format!("{shown} is an image; give the ROS map YAML that names it (or a MovingAI .map)")));
            }
            match map_format(file, &bytes) {
                MapFormat::MovingAi => parse_movingai_map(text(&shown, &bytes)?, resolution, origin).map_err(|e| map_error(&shown, e)),
                MapFormat::Ros => {
                    for (key, set) in [("resolution", spec.resolution.is_some()), ("origin", spec.origin.is_some())] {
                        if set {
                            return Err(at(&format!("map.{key}"), format!("does not apply to a ROS map (its YAML, {shown}, sets `{key}`)")));
                        }
                    }
                    let meta = parse_ros_yaml(text(&shown, &bytes)?).map_err(|e| map_error(&shown, e))?;
                    let image = join_relative(file, &meta.image);
                    let image_shown = files.display(&image);
                    let img_err = |m: String| ScenarioError::new("image", m).at_line(meta.image_line).in_file(shown.clone());
                    let img_bytes = files.read(&image).map_err(|e| img_err(format!("cannot read {image_shown}: {e}")))?;
                    let img = decode_image(&img_bytes).map_err(|e| img_err(format!("{image_shown}: {e}")))?;
                    let cells = ros_occupancy(&meta, &img, unknown_free);
                    OccupancyGrid::from_top_down(img.width, img.height, meta.resolution, meta.origin, meta.yaw, &cells)
                        .map_err(|e| ScenarioError::new("", e.message).in_file(shown.clone()))
                }
            }
        }
    }
}
