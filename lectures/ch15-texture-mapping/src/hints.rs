//! `cargo run -p ch15 -- hint CRATE N`: the hints of each exercise, one
//! level more each time it is asked (rustlings' `hint`, graded). The
//! last level is close to the answer; the levels seen are kept in
//! `out/hints-seen.txt`.

use std::path::Path;

/// The exercise a hint is asked for: `krate` and `number` as named, or
/// where they are left out, the first exercise (of `krate`, or of the
/// lecture) that does not pass yet, found by judging the crates in order.
pub fn next(
    root: &Path,
    krate: Option<String>,
    number: Option<u32>,
) -> Result<(String, u32), String> {
    if let (Some(k), Some(n)) = (&krate, number) {
        return Ok((k.clone(), n));
    }
    let filter: Vec<String> = krate.into_iter().collect();
    for name in crate::exercises::chosen(&filter)? {
        let rows = crate::exercises::statuses(root, &[name], crate::exercises::TIME_LIMIT)?;
        if let Some(r) = rows
            .iter()
            .find(|r| r.status != crate::harness::Status::Passing)
        {
            say!(
                "(the first unfinished exercise: {name} {})",
                r.exercise.number
            );
            return Ok((name.to_string(), r.exercise.number));
        }
    }
    Err("every exercise passes: there is no hint left to ask for".to_string())
}

/// The hints of exercise `number` of `krate`, or a one-line error.
pub fn of(krate: &str, number: u32) -> Result<&'static [&'static str], String> {
    let Some(registry) = crate::exercises::registry(krate) else {
        return Err(format!(
            "no crate `{krate}` has exercises (they are: {})",
            crate::exercises::CRATES.join(", ")
        ));
    };
    registry
        .iter()
        .find(|e| e.number == number)
        .map(|e| e.hints)
        .ok_or_else(|| format!("{krate} has no exercise {number}"))
}

/// Prints hint `level` (1-based) of the exercise, or the next one not
/// yet seen (remembered in `seen_file`), with how many there are.
pub fn show(krate: &str, number: u32, level: Option<u32>, seen_file: &Path) -> Result<(), String> {
    let hints = of(krate, number)?;
    let key = format!("{krate} {number} ");
    let seen = std::fs::read_to_string(seen_file).unwrap_or_default();
    let last = seen
        .lines()
        .filter_map(|l| l.strip_prefix(&key)?.parse::<u32>().ok())
        .max()
        .unwrap_or(0);
    let k = match level {
        Some(k) if k == 0 || k as usize > hints.len() => {
            return Err(format!(
                "{krate} {number} has hint levels 1 to {}",
                hints.len()
            ));
        }
        Some(k) => k,
        None => (last + 1).min(hints.len() as u32),
    };
    say!("exercise {number} of {krate}, hint {k} of {}:", hints.len());
    say!("  {}", hints[k as usize - 1]);
    if (k as usize) < hints.len() {
        say!("(ask again for the next one)");
    }
    if k > last {
        if let Some(dir) = seen_file.parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        let _ = std::fs::write(seen_file, format!("{seen}{key}{k}\n"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_exercise_has_two_or_three_hints() {
        for name in crate::exercises::CRATES {
            for ex in crate::exercises::registry(name).unwrap() {
                let hints = of(name, ex.number).unwrap();
                assert!((2..=3).contains(&hints.len()), "{name} {}", ex.number);
            }
        }
        assert!(of("rational", 9).is_err() && of("canvas", 1).is_err());
    }

    #[test]
    fn each_ask_gives_the_next_level() {
        let dir = std::env::temp_dir().join(format!("ch15-hints-{}", std::process::id()));
        let seen = dir.join("seen.txt");
        for _ in 0..4 {
            show("rational", 3, None, &seen).unwrap();
        }
        let text = std::fs::read_to_string(&seen).unwrap();
        assert_eq!(text, "rational 3 1\nrational 3 2\nrational 3 3\n");
        assert!(show("rational", 3, Some(4), &seen).is_err());
        let _ = std::fs::remove_dir_all(dir);
    }
}
