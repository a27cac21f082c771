//! The line of a key path in the scenario text, for errors found after parsing (planner
//! fields are checked after the merge with the preset, `version` after the schema): read from
//! the YAML library's own spans, not by searching the text.
//!
//! The text is read once more into a tree of spanned nodes (keys and positions only; every
//! scalar is skipped: [`Kind::Tree`]), and the path is followed through it.

use crate::yaml::kind::{Kind, Schema, Val};
use crate::yaml::Spanned;

/// A YAML node with the spans of its children.
enum Node {
    Map(Vec<(String, Spanned<Node>)>),
    Seq(Vec<Spanned<Node>>),
    Leaf,
}

impl Schema for Node {
    const KIND: &'static Kind = &Kind::Tree;
    fn from_val(v: Val) -> Self {
        match v {
            Val::Tree(entries) => Node::Map(entries.into_iter().map(|(k, v)| (k, Spanned::from_val(v))).collect()),
            Val::List(items) => Node::Seq(items.into_iter().map(Spanned::from_val).collect()),
            _ => Node::Leaf,
        }
    }
}

/// 1-based line of the deepest key of `path` (`planner.escape.clearance`, `obstacles[3].radius`,
/// `planner.escape.kind[1]`) that the text has; `None` when not even its first key is there.
pub fn key_line(text: &str, path: &str) -> Option<u64> {
    let root: Spanned<Node> = crate::yaml::from_yaml_schema(text).ok()?;
    let mut node = &root;
    let mut line = None;
    for part in path.split('.') {
        let (name, indices) = part.split_once('[').map_or((part, ""), |(n, rest)| (n, rest));
        let Node::Map(entries) = &node.value else { break };
        let Some((_, child)) = entries.iter().find(|(k, _)| k == name) else { break };
        node = child;
        line = Some(child.referenced.line());
        for index in indices.split('[').filter_map(|s| s.trim_end_matches(']').parse::<usize>().ok()) {
            let Node::Seq(items) = &node.value else { return line };
            let Some(item) = items.get(index) else { return line };
            node = item;
            line = Some(item.referenced.line());
        }
    }
    line.filter(|&l| l > 0)
}
