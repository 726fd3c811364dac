//! `polar export --lang c`: a declaration (a file, or the paper's systems by name) as
//! C99 `<name>.h` and `<name>.c`.

use crate::Failure;
use std::path::PathBuf;

use polar::declared;
use polar::experiments::SystemKind;

use crate::args::SystemName;

/// The language exported.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum Language {
    /// C99: `<name>.h` and `<name>.c`, `double` and `float` (`_f32`).
    C,
}

/// A declaration to export, and where.
#[derive(clap::Args)]
#[command(group(clap::ArgGroup::new("source").required(true).args(["system", "spec"])))]
pub(crate) struct Args {
    /// A declaration: the body of a `polar_controller!` block (see polar/specs/).
    #[arg(long)]
    spec: Option<PathBuf>,
    /// One of the paper's systems: `a` (eq. 52) or `b` (eq. 53).
    #[arg(long, value_enum, ignore_case = true)]
    system: Option<SystemName>,
    /// The language: `c`.
    #[arg(long, value_enum)]
    lang: Language,
    /// The directory the files are written into (created if missing).
    #[arg(long)]
    out: PathBuf,
}

/// The paper's declarations, as `polar/specs/` holds them.
const SYSTEM_A: &str = include_str!("../../../specs/system_a.polar");
const SYSTEM_B: &str = include_str!("../../../specs/system_b.polar");

pub(crate) fn run(args: &Args) -> Result<(), Failure> {
    let (text, origin) = match (&args.spec, args.system.map(SystemKind::from)) {
        (Some(path), _) => {
            let origin = path.display().to_string();
            let text =
                std::fs::read_to_string(path).map_err(|e| format!("cannot read {origin}: {e}"))?;
            (text, origin)
        }
        (None, Some(SystemKind::A)) => (SYSTEM_A.to_owned(), "system_a.polar".to_owned()),
        (None, Some(SystemKind::B)) => (SYSTEM_B.to_owned(), "system_b.polar".to_owned()),
        (None, None) => {
            return Err(Failure::Usage(
                "give --spec FILE or --system a|b".to_owned(),
            ))
        }
    };
    let Language::C = args.lang;
    let export = declared::export_c(&text, &origin)?;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| format!("cannot create {}: {e}", args.out.display()))?;
    for (extension, contents) in [("h", &export.header), ("c", &export.source)] {
        let path = args.out.join(format!("{}.{extension}", export.stem));
        std::fs::write(&path, contents)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        println!("{}", path.display());
    }
    Ok(())
}
