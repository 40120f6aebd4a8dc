//! The part of an SRDF (MoveIt's semantic robot description) that collision checking reads:
//! the `<disable_collisions link1=".." link2=".." reason=".."/>` pairs.

/// One `disable_collisions` entry.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DisabledPair {
    /// First link name (URDF).
    pub link1: String,
    /// Second link name (URDF).
    pub link2: String,
    /// The SRDF's reason (`Adjacent`, `Never`, `Default`, ...), empty when absent.
    pub reason: String,
}

/// Reads every `disable_collisions` element of an SRDF document.
pub fn disabled_pairs(text: &str) -> Result<Vec<DisabledPair>, String> {
    let doc = roxmltree::Document::parse(text).map_err(|e| format!("the SRDF cannot be parsed: {e}"))?;
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(format!("the SRDF's root element is <{}>, expected <robot>", root.tag_name().name()));
    }
    let mut out = Vec::new();
    for node in root.children().filter(|n| n.is_element() && n.tag_name().name() == "disable_collisions") {
        let get = |a: &str| {
            node.attribute(a).map(str::to_string).ok_or_else(|| {
                let pos = doc.text_pos_at(node.range().start);
                format!("the SRDF's <disable_collisions> at line {} has no '{a}' attribute", pos.row)
            })
        };
        out.push(DisabledPair {
            link1: get("link1")?,
            link2: get("link2")?,
            reason: node.attribute("reason").unwrap_or("").to_string(),
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_pairs_and_refuses_a_missing_link() {
        let text = r#"<robot name="r"><disable_collisions link1="a" link2="b" reason="Adjacent"/>
            <group name="g"/><disable_collisions link1="c" link2="d"/></robot>"#;
        let pairs = disabled_pairs(text).unwrap();
        assert_eq!(pairs.len(), 2);
        assert_eq!(
            (pairs[0].link1.as_str(), pairs[0].link2.as_str(), pairs[0].reason.as_str()),
            ("a", "b", "Adjacent")
        );
        assert_eq!(pairs[1].reason, "");
        let err = disabled_pairs(
            r#"<robot>
<disable_collisions link1="a"/></robot>"#,
        )
        .unwrap_err();
        assert!(err.contains("line 2") && err.contains("link2"), "{err}");
        assert!(disabled_pairs("<robot").is_err());
    }

    #[test]
    fn the_embedded_srdf_lists_398_pairs() {
        assert_eq!(disabled_pairs(super::super::EMBEDDED_SRDF).unwrap().len(), 398);
    }
}
