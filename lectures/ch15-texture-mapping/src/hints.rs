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
/// yet seen (remembered in `seen_file`), with how many there are. A
/// `seen_file` that cannot be read or written (a link, a FIFO, too large,
/// not UTF-8, an unwritable folder) costs a one-line warning, never the
/// hint.
pub fn show(krate: &str, number: u32, level: Option<u32>, seen_file: &Path) -> Result<(), String> {
    let hints = of(krate, number)?;
    let key = format!("{krate} {number} ");
    let seen = crate::state::read(seen_file).unwrap_or_else(|why| {
        eprintln!(
            "ch15: ignoring {} (the hints seen): {why}",
            seen_file.display()
        );
        None
    });
    let seen = seen.unwrap_or_default();
    let count = hints.len() as u32;
    let last = seen
        .lines()
        .filter_map(|l| l.strip_prefix(&key)?.parse::<u32>().ok())
        .map(|k| k.min(count))
        .max()
        .unwrap_or(0);
    let k = match level {
        Some(k) if k == 0 || k > count => {
            return Err(format!("{krate} {number} has hint levels 1 to {count}"));
        }
        Some(k) => k,
        None => last.saturating_add(1).min(count),
    };
    say!("exercise {number} of {krate}, hint {k} of {count}:");
    say!("  {}", hints[k as usize - 1]);
    if k < count {
        say!("(ask again for the next one)");
    }
    if k > last {
        let remembered = seen_file
            .parent()
            .map_or(Ok(()), std::fs::create_dir_all)
            .map_err(|e| e.to_string())
            .and_then(|()| crate::state::write(seen_file, &format!("{seen}{key}{k}\n")));
        if let Err(why) = remembered {
            eprintln!(
                "ch15: could not remember this hint in {}: {why}",
                seen_file.display()
            );
        }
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

    /// A level stored past the last, a huge one, a file that is a link to
    /// a picture, or not UTF-8: the hint is shown, the picture untouched.
    #[test]
    fn a_hostile_seen_file_never_stops_a_hint() {
        let dir = tempfile::tempdir().unwrap();
        let seen = dir.path().join("seen.txt");
        std::fs::write(&seen, "rational 3 4294967295\n").unwrap();
        show("rational", 3, None, &seen).unwrap();
        std::fs::write(&seen, b"\xff\xfe").unwrap();
        show("rational", 3, None, &seen).unwrap();
        #[cfg(unix)]
        {
            let picture = dir.path().join("photo.png");
            std::fs::write(&picture, b"\x89PNG a picture").unwrap();
            std::fs::remove_file(&seen).unwrap();
            std::os::unix::fs::symlink(&picture, &seen).unwrap();
            show("rational", 3, None, &seen).unwrap();
            assert_eq!(std::fs::read(&picture).unwrap(), b"\x89PNG a picture");
        }
    }
}
