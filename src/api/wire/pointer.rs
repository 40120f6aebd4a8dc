//! JSON Pointers (RFC 6901): the one escaper, and pointers from serde paths.

/// Escapes one reference token: `~` becomes `~0`, `/` becomes `~1`.
pub fn escape(key: &str) -> String {
    key.replace('~', "~0").replace('/', "~1")
}

/// Joins a JSON Pointer and a key (escaped) or an index.
pub fn join(base: &str, key: impl std::fmt::Display) -> String {
    format!("{base}/{}", escape(&key.to_string()))
}

/// A JSON Pointer from a serde path (sequence indices and map keys; enum steps leave no token).
pub fn from_path(path: &serde_path_to_error::Path) -> String {
    use serde_path_to_error::Segment;
    let mut out = String::new();
    for seg in path.iter() {
        match seg {
            Segment::Seq { index } => out = join(&out, index),
            Segment::Map { key } => out = join(&out, key),
            Segment::Enum { .. } | Segment::Unknown => {}
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_are_escaped() {
        assert_eq!(join("/a", "b/c~d"), "/a/b~1c~0d");
        assert_eq!(join("", 3), "/3");
    }
}
