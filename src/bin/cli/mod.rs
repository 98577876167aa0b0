//! What the command-line tools of src/bin share: the value parser of bounded numbers, so
//! that a value outside its range is an error naming the option (clap adds the name).

/// A clap value parser for finite numbers in `[lo, hi]`; the error gives the range.
pub fn within(lo: f64, hi: f64) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync {
    move |text| {
        let x: f64 = text
            .trim()
            .parse()
            .map_err(|_| format!("{text} is not a number"))?;
        if x.is_finite() && (lo..=hi).contains(&x) {
            Ok(x)
        } else {
            Err(format!("{text} is outside [{lo}, {hi}]"))
        }
    }
}
