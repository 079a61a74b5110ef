//! The docs describe the present: the crate's version is the changelog's
//! latest release, `docs/validation.md` carries no dated heading, and the
//! IPOPT comparison keeps one current results file.

use std::path::Path;

fn read(rel: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)).unwrap()
}

#[test]
fn the_crate_version_is_the_changelogs_latest_release() {
    let changelog = read("CHANGELOG.md");
    let latest = changelog
        .lines()
        .filter_map(|l| l.strip_prefix("## ["))
        .filter_map(|l| l.split(']').next())
        .find(|v| *v != "Unreleased")
        .expect("a released version in CHANGELOG.md");
    assert_eq!(latest, env!("CARGO_PKG_VERSION"));
    let client = read("clients/python/pyproject.toml");
    assert!(
        client.contains(&format!("version = \"{latest}\"")),
        "clients/python/pyproject.toml's version is not {latest}"
    );
}

#[test]
fn validation_md_has_no_dated_heading() {
    let doc = read("docs/validation.md");
    let dated: Vec<&str> = doc
        .lines()
        .filter(|l| l.starts_with('#'))
        .filter(|l| {
            l.as_bytes()
                .windows(5)
                .any(|w| w[0..4].iter().all(u8::is_ascii_digit) && w[4] == b'-' && w[0] == b'2')
        })
        .collect();
    assert!(dated.is_empty(), "dated headings: {dated:?}");
}

#[test]
fn the_ipopt_comparison_keeps_one_current_results_file() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tools/ipopt/results");
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["compare.json", "compare.md"]);
}
