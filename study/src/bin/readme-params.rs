//! `readme-params`: rewrites the README's parameter table (between `<!-- params:begin -->` and
//! `<!-- params:end -->`) from modelDescription/modelDescription.xml. With `--check`, fails
//! instead if the README is out of date.

use anyhow::{Context, bail};
use railbridge::ModelDescription;
use wouri_study::params_table::{splice, table};

fn main() -> anyhow::Result<()> {
    let check = std::env::args().skip(1).any(|a| a == "--check");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let xml_path = root.join("modelDescription/modelDescription.xml");
    let readme_path = root.join("README.md");
    let xml =
        std::fs::read(&xml_path).with_context(|| format!("cannot read {}", xml_path.display()))?;
    let md = ModelDescription::parse(&xml)?;
    let readme = std::fs::read_to_string(&readme_path)
        .with_context(|| format!("cannot read {}", readme_path.display()))?;
    let updated = splice(&readme, &table(&md))?;
    if updated == readme {
        eprintln!("README.md: parameter table is current");
    } else if check {
        bail!(
            "README.md's parameter table is out of date: run `cargo run -p wouri-study --bin readme-params`"
        );
    } else {
        std::fs::write(&readme_path, updated)
            .with_context(|| format!("cannot write {}", readme_path.display()))?;
        eprintln!("README.md: parameter table rewritten");
    }
    Ok(())
}
