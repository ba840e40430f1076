//! The command line's small languages, read into the library's types: a map axis
//! `NAME=LOW:HIGH:COUNT`, a shard `K/N`, a bound `NAME=LO:HI` and a list of free parameters
//! `NAME,NAME`. Every NAME is a parameter of the registry as users type it
//! ([`Param::parse`]).

use crate::design::{Design, Param};
use crate::study::batch::{Axis, BatchError, Shard};

/// A finite number, or what is wrong with `s`.
fn number(s: &str) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| format!("`{s}` is not a number"))
}

/// Parses a map axis `NAME=LOW:HIGH:COUNT`, e.g. `layover=20:70:51` or `lift.twist=-3:3:25`,
/// and checks it against the parameter's limits.
pub fn axis(spec: &str, design: &Design) -> Result<Axis, BatchError> {
    let bad = |why: &str| {
        BatchError::Spec(format!(
            "axis `{spec}`: {why}; write NAME=LOW:HIGH:COUNT, e.g. layover=20:70:51"
        ))
    };
    let (name, range) = spec.split_once('=').ok_or_else(|| bad("no `=`"))?;
    let param = Param::parse(name, design).map_err(|e| BatchError::Spec(e.0))?;
    let parts: Vec<&str> = range.split(':').collect();
    let [lo, hi, n] = parts[..] else {
        return Err(bad("expected three numbers after `=`"));
    };
    let count = n
        .trim()
        .parse::<usize>()
        .map_err(|_| bad(&format!("`{n}` is not a whole number of values")))?;
    let axis = Axis {
        param,
        low: number(lo).map_err(|e| bad(&e))?,
        high: number(hi).map_err(|e| bad(&e))?,
        count,
    };
    axis.validate(design)?;
    Ok(axis)
}

/// Parses a shard `K/N` with 1 ≤ K ≤ N.
pub fn shard(s: &str) -> Result<Shard, BatchError> {
    let bad = || BatchError::Spec(format!("shard `{s}`: write K/N with 1 ≤ K ≤ N, e.g. 2/8"));
    let (k, n) = s.split_once('/').ok_or_else(bad)?;
    let index: usize = k.trim().parse().map_err(|_| bad())?;
    let count: usize = n.trim().parse().map_err(|_| bad())?;
    if count == 0 || index == 0 || index > count {
        return Err(bad());
    }
    Ok(Shard { index, count })
}

/// Parses a bound `NAME=LO:HI` (not yet checked against the parameter's limits).
pub fn bound(spec: &str, design: &Design) -> Result<(Param, f64, f64), String> {
    let (name, range) = spec
        .split_once('=')
        .ok_or_else(|| format!("`{spec}`: write NAME=LO:HI, e.g. layover=20:60"))?;
    let param = Param::parse(name, design).map_err(|e| e.0)?;
    let (lo, hi) = range
        .split_once(':')
        .and_then(|(l, h)| Some((number(l).ok()?, number(h).ok()?)))
        .ok_or_else(|| format!("`{spec}`: write NAME=LO:HI with numbers"))?;
    Ok((param, lo, hi))
}

/// Parses a comma-separated list of parameter names (empty names skipped).
pub fn names(list: &str, design: &Design) -> Result<Vec<Param>, String> {
    list.split(',')
        .filter(|n| !n.trim().is_empty())
        .map(|n| Param::parse(n, design).map_err(|e| e.0))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_are_k_of_n() {
        assert!(shard("0/3").is_err());
        assert!(shard("4/3").is_err());
        assert!(shard("2").is_err());
        assert_eq!(shard("2/3"), Ok(Shard { index: 2, count: 3 }));
    }

    #[test]
    fn bounds_and_lists_name_registry_parameters() {
        let d = Design::builtin("classic2d").expect("built in");
        assert_eq!(
            bound("stand-up=40:60", &d),
            Ok((Param::Throw(crate::throw::ThrowParam::StandUp), 40.0, 60.0))
        );
        assert!(bound("layover=40", &d).is_err());
        assert_eq!(names("layover, all.twist,", &d).map(|v| v.len()), Ok(2));
        assert!(names("layover,nope", &d).is_err());
    }
}
