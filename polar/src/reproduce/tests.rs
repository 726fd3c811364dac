use super::*;

#[test]
fn every_path_figure_draws_runs_of_the_catalogue() {
    let names: Vec<String> = catalogue().into_iter().map(|e| e.name).collect();
    for (file, _, runs) in PATH_FIGURES {
        for run in runs {
            assert!(
                names.iter().any(|n| n == run),
                "{file} draws {run}, not in the catalogue"
            );
        }
    }
}

/// The committed reproduction is the reference: a change that moves any number the paper
/// is compared on shows here, byte for byte.
#[test]
fn the_reproduction_writes_the_committed_summary_byte_for_byte() {
    let out = std::env::temp_dir().join(format!("polar-reproduce-{}", std::process::id()));
    std::fs::create_dir_all(&out).unwrap();
    let mut seen = Vec::new();
    let reproduction = reproduce(&out, None, |p| seen.push((p.index, p.count))).unwrap();
    let count = catalogue().len();
    assert_eq!(seen, (0..count).map(|i| (i, count)).collect::<Vec<_>>());
    assert_eq!(reproduction.summaries.len(), count);
    let committed = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/figures/summary.json");
    let expected = std::fs::read_to_string(committed).unwrap();
    let written = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(
        written == expected,
        "summary.json differs from docs/figures/summary.json"
    );
    for (file, ..) in PATH_FIGURES {
        assert!(out.join(file).is_file(), "{file} not written");
    }
    std::fs::remove_dir_all(&out).unwrap();
}
