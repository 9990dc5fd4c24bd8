//! PNG output that never leaves a half-written file.

use crate::Raster;
use image::codecs::png::PngEncoder;
use image::{ImageBuffer, Rgb};
use std::fmt;
use std::path::{Path, PathBuf};

/// A finished image, ready to be written: 8-bit RGB (checker panels and
/// figures) or 16-bit RGB (the uv panels of `SCENES.md`).
#[derive(Clone, Debug, PartialEq)]
pub enum Picture {
    /// 8 bits a channel.
    Rgb8(image::RgbImage),
    /// 16 bits a channel.
    Rgb16(ImageBuffer<Rgb<u16>, Vec<u16>>),
}

/// Why a picture could not be written.
#[derive(Debug)]
pub struct SaveError {
    path: PathBuf,
    reason: String,
}

impl fmt::Display for SaveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "cannot write {}: {}",
            crate::quoted(&self.path),
            self.reason
        )
    }
}

impl std::error::Error for SaveError {}

impl From<&Raster<[u8; 3]>> for Picture {
    fn from(r: &Raster<[u8; 3]>) -> Self {
        let data = r.channels_top_down();
        Picture::Rgb8(ImageBuffer::from_raw(r.width(), r.height(), data).expect("sizes agree"))
    }
}

impl From<&Raster<[u16; 3]>> for Picture {
    fn from(r: &Raster<[u16; 3]>) -> Self {
        let data = r.channels_top_down();
        Picture::Rgb16(ImageBuffer::from_raw(r.width(), r.height(), data).expect("sizes agree"))
    }
}

impl Picture {
    /// Width and height in pixels.
    pub fn dimensions(&self) -> (u32, u32) {
        match self {
            Picture::Rgb8(i) => i.dimensions(),
            Picture::Rgb16(i) => i.dimensions(),
        }
    }

    /// The channels of pixel `(i, j)`, column from the left and row from
    /// the bottom (`SCENES.md`), as the file holds them (8 or 16 bits);
    /// `None` outside the picture.
    pub fn channels(&self, i: u32, j: u32) -> Option<[u16; 3]> {
        let (w, h) = self.dimensions();
        if i >= w || j >= h {
            return None;
        }
        let y = h - 1 - j;
        Some(match self {
            Picture::Rgb8(p) => p.get_pixel(i, y).0.map(u16::from),
            Picture::Rgb16(p) => p.get_pixel(i, y).0,
        })
    }

    /// The picture in 8-bit colours, in window coordinates (a 16-bit one
    /// by its channels' high bytes, as a figure shows the uv image).
    pub fn eight_bit(&self) -> crate::Raster<[u8; 3]> {
        let (w, h) = self.dimensions();
        let shift = match self {
            Picture::Rgb8(_) => 0,
            Picture::Rgb16(_) => 8,
        };
        crate::Raster::new(w, h, [0u8; 3]).par_map(|i, j, _| {
            let c = self.channels(i, j).unwrap_or([0; 3]);
            c.map(|c| (c >> shift) as u8)
        })
    }

    /// Writes the picture as a PNG at `path`: first to a temporary file in
    /// the same folder, created exclusively under an unpredictable name
    /// (`.NAME.XXXXXX.tmp`, never through a link planted there), then
    /// renamed over `path`, so `path` is either left as it was or holds
    /// the whole new picture. The folder must exist; an existing `path`
    /// that is not a regular file (a folder, a FIFO, a device) is refused,
    /// not replaced.
    pub fn save(&self, path: &Path) -> Result<(), SaveError> {
        let fail = |reason: String| SaveError {
            path: path.to_path_buf(),
            reason,
        };
        let name = path
            .file_name()
            .ok_or_else(|| fail("the path names no file".into()))?;
        if path.is_dir() {
            return Err(fail("it is a folder".into()));
        }
        if let Ok(meta) = std::fs::metadata(path)
            && !meta.is_file()
        {
            return Err(fail("it is not a regular file".into()));
        }
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        if !dir.is_dir() {
            return Err(fail(format!(
                "the folder {} does not exist",
                crate::quoted(dir)
            )));
        }
        // The temporary name is `.NAME.XXXXXX.tmp`, NAME cut to 200 bytes so
        // that an `--out` name of up to 255 bytes (the usual limit) fits.
        let name = name.to_string_lossy();
        let mut cut = name.len().min(200);
        while !name.is_char_boundary(cut) {
            cut -= 1;
        }
        let prefix = format!(".{}.", &name[..cut]);
        let png = crate::unfinished::PNG_SIGNATURE;
        crate::unfinished::remove_stale(dir, &prefix, ".tmp", &[png]);
        // tempfile's message ends with the temporary's name, which no
        // one asked for: the folder and the reason alone.
        let mut tmp = crate::unfinished::temporary_in(dir, &prefix, ".tmp").map_err(|e| {
            let reason = std::io::Error::from(e.kind());
            fail(format!(
                "the folder {} cannot be written: {reason}",
                crate::quoted(dir)
            ))
        })?;
        let _listed = crate::unfinished::Unfinished::new(tmp.path());
        let mut writer = std::io::BufWriter::new(tmp.as_file_mut());
        // The PNG encoder itself, which `write_to(.., ImageFormat::Png)`
        // calls: `write_to` would compile every encoder image has, here.
        let written = match self {
            Picture::Rgb8(i) => i.write_with_encoder(PngEncoder::new(&mut writer)),
            Picture::Rgb16(i) => i.write_with_encoder(PngEncoder::new(&mut writer)),
        };
        written.map_err(|e| fail(e.to_string()))?;
        use std::io::Write;
        writer.flush().map_err(|e| fail(e.to_string()))?;
        drop(writer);
        // On any error above, dropping `tmp` removes the temporary file.
        tmp.persist(path).map_err(|e| fail(e.error.to_string()))?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_flipped_to_top_down() {
        let mut r = Raster::new(1, 2, [0u8; 3]);
        r.set(0, 1, [255, 0, 0]);
        let Picture::Rgb8(img) = Picture::from(&r) else {
            panic!("8-bit")
        };
        assert_eq!(img.get_pixel(0, 0).0, [255, 0, 0]);
    }

    #[test]
    fn failed_save_leaves_nothing() {
        let dir = std::env::temp_dir().join(format!("canvas-save-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let pic = Picture::from(&Raster::new(2, 2, [1u8; 3]));
        assert!(pic.save(&dir.join("missing/x.png")).is_err());
        assert!(pic.save(&dir).is_err());
        #[cfg(unix)]
        {
            // A FIFO as --out is refused (not replaced, and no hang).
            let fifo = dir.join("fifo.png");
            let made = std::process::Command::new("mkfifo").arg(&fifo).status();
            if made.is_ok_and(|s| s.success()) {
                assert!(pic.save(&fifo).is_err());
                std::fs::remove_file(&fifo).unwrap();
            }
        }
        pic.save(&dir.join("ok.png")).unwrap();
        let names: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, ["ok.png"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A file name of 255 bytes (the usual limit) is written: the
    /// temporary name beside it must not be longer than the file system takes.
    #[test]
    fn the_longest_file_name_is_written() {
        let dir = std::env::temp_dir().join(format!("canvas-long-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for name in ["a".repeat(251) + ".png", "é".repeat(125) + "x.png"] {
            assert_eq!(name.len(), 255);
            let path = dir.join(&name);
            Picture::from(&Raster::new(2, 2, [9u8; 3]))
                .save(&path)
                .unwrap();
            assert!(path.is_file());
        }
        let left = std::fs::read_dir(&dir).unwrap().count();
        assert_eq!(left, 2, "a temporary file was left");
        let _ = std::fs::remove_dir_all(dir);
    }
}
