//! A parameter study: one flutter analysis per value of a numeric case key
//! (`aeroflutter sweep`), the values analysed in parallel. A value whose case
//! or analysis fails keeps its error; the others are kept.

use crate::case::{self, Case, Override};
use crate::error::Error;
use crate::flutter::{analyse, FlutterAnalysis};
use rayon::prelude::*;
use std::path::Path;

/// The swept key and its values (as numbers and as TOML values).
#[derive(Clone, Debug)]
pub struct SweptKey {
    pub key: String,
    pub values: Vec<(f64, toml::Value)>,
}

/// The case of each value: the text with `overrides`, then the swept key
/// at that value.
pub fn cases(
    file: &Path,
    text: &str,
    swept: &SweptKey,
    overrides: &[Override],
) -> Vec<Result<Case, Error>> {
    swept
        .values
        .iter()
        .map(|(_, value)| {
            let mut all = overrides.to_vec();
            all.push(Override {
                key: swept.key.clone(),
                value: value.clone(),
            });
            case::parse(file, text, &all).map_err(Error::from)
        })
        .collect()
}

/// One flutter analysis per case, in parallel; `done` is called as each
/// ends (for a progress bar).
pub fn analyse_all<'a>(
    cases: &'a [Result<Case, Error>],
    done: &(dyn Fn() + Sync),
) -> Vec<Result<(&'a Case, FlutterAnalysis), Error>> {
    crate::linalg::single_threaded();
    cases
        .par_iter()
        .map(|c| {
            let c = c.as_ref().map_err(Clone::clone)?;
            let r = analyse(c);
            done();
            Ok((c, r?))
        })
        .collect()
}
