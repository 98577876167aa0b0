//! The generated blocks of this project's README: the packager rewrites what lies between a
//! pair of HTML-comment markers (`<!-- NAME:begin -->` ... `<!-- NAME:end -->`) and leaves the
//! rest of the file as it is. The variable tables of the FMUs and the mission summary use it.

use fmi_export::{documentation, ModelInfo};

/// `readme` with the text between `<!-- {block}:begin -->` and the next
/// `<!-- {block}:end -->` replaced by `content`.
pub fn with_block(readme: &str, block: &str, content: &str) -> Result<String, String> {
    let begin = format!("<!-- {block}:begin -->");
    let end = format!("<!-- {block}:end -->");
    let missing = || format!("README.md lacks the markers {begin} and, after it, {end}");
    let a = readme.find(&begin).ok_or_else(missing)?;
    let b = a + readme[a..].find(&end).ok_or_else(missing)?;
    Ok(format!(
        "{}{begin}\n{content}{}",
        &readme[..a],
        &readme[b..]
    ))
}

/// `readme` with the model's variable table (block `variables:<Model>`) made current.
pub fn with_variable_table(readme: &str, info: &ModelInfo) -> Result<String, String> {
    with_block(
        readme,
        &format!("variables:{}", info.name),
        &documentation::markdown_table(info),
    )
}

#[cfg(test)]
mod tests {
    use super::with_block;

    #[test]
    fn only_the_text_between_the_markers_changes() {
        let readme = "intro\n<!-- x:begin -->\nold\n<!-- x:end -->\nrest\n";
        let out = with_block(readme, "x", "new\n").unwrap();
        assert_eq!(out, "intro\n<!-- x:begin -->\nnew\n<!-- x:end -->\nrest\n");
        assert_eq!(with_block(&out, "x", "new\n").unwrap(), out);
        assert!(with_block("no markers", "x", "").is_err());
        assert!(with_block("<!-- x:end --> <!-- x:begin -->", "x", "").is_err());
    }
}
