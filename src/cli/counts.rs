//! Whole-number flags (throw counts, seeds): parsed wide enough that a negative or oversized
//! value gets the same "out of range: allowed …" message the float flags give, instead of clap's
//! "unexpected argument '-1'" or "invalid digit".

/// A parser of a whole number in `lo..=hi`, for clap's `value_parser`.
pub fn count(lo: u64, hi: u64) -> impl Fn(&str) -> Result<u64, String> + Clone + Send + Sync {
    move |s: &str| {
        let v: i128 = s
            .trim()
            .parse()
            .map_err(|_| format!("`{s}` is not a whole number"))?;
        if v < i128::from(lo) || v > i128::from(hi) {
            return Err(format!(
                "{v} is out of range: allowed at least {lo} and at most {hi}"
            ));
        }
        u64::try_from(v).map_err(|_| format!("{v} is out of range"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_and_oversized_counts_get_the_range() {
        let p = count(1, 100);
        assert_eq!(p("7"), Ok(7));
        assert_eq!(
            p("-1").unwrap_err(),
            "-1 is out of range: allowed at least 1 and at most 100"
        );
        assert!(p("101").unwrap_err().contains("out of range"));
        assert!(p("1.5").unwrap_err().contains("not a whole number"));
        let seed = count(0, u64::MAX);
        assert_eq!(seed("18446744073709551615"), Ok(u64::MAX));
        assert!(
            seed("18446744073709551616")
                .unwrap_err()
                .contains("out of range")
        );
    }
}
