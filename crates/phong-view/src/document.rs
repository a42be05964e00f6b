//! The scene being viewed as a document: where it came from (the demo, a TOML file, an OBJ
//! model), the text it was loaded from (which [`phong_scene::save`] needs to write meshes back as
//! references to their files), saving it, and noticing when its file changes on disk.

use phong_model::Scene;
use phong_scene::{LoadOptions, Origin};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

/// How often the scene file's modification time is checked.
pub const POLL_INTERVAL: Duration = Duration::from_secs(1);
/// Where the demo scene is saved when it has no file of its own.
const DEMO_FILE: &str = "demo.toml";

/// Where the scene came from.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// The built-in demo.
    Demo,
    /// A TOML scene file, with the text it was read from.
    Toml {
        /// The file.
        path: PathBuf,
        /// Its text when last loaded.
        text: String,
    },
    /// An OBJ model framed and lit by the default rig.
    Model(PathBuf),
}

/// A loaded scene and its source.
#[derive(Clone, Debug)]
pub struct Document {
    /// The scene as loaded (the viewer edits a copy).
    pub scene: Scene,
    /// Where it came from.
    pub source: Source,
    /// The file's modification time when loaded.
    modified: Option<SystemTime>,
    /// When the file was last checked.
    checked: Instant,
}

impl Document {
    /// Loads `path` (`None`: the built-in demo). Errors are the loader's (file, line, key).
    pub fn load(path: Option<&Path>) -> Result<Document, String> {
        let Some(path) = path else {
            return Ok(Document::new(phong_scene::demo_scene().scene, Source::Demo));
        };
        let loaded = phong_scene::load(path, &LoadOptions::default()).map_err(|e| e.to_string())?;
        let is_toml = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("toml"));
        let source = if is_toml {
            // The text the scene was parsed from; read again (a race with an editor only means
            // the next poll reloads).
            let text = std::fs::read_to_string(path)
                .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
            Source::Toml {
                path: path.to_path_buf(),
                text,
            }
        } else {
            Source::Model(path.to_path_buf())
        };
        let mut doc = Document::new(loaded.scene, source);
        doc.modified = modified(path);
        Ok(doc)
    }

    fn new(scene: Scene, source: Source) -> Document {
        Document {
            scene,
            source,
            modified: None,
            checked: Instant::now(),
        }
    }

    /// The file the scene was read from, if any.
    pub fn path(&self) -> Option<&Path> {
        match &self.source {
            Source::Demo => None,
            Source::Toml { path, .. } | Source::Model(path) => Some(path),
        }
    }

    /// Where "save scene" writes by default: the scene file itself, `MODEL.toml` beside a
    /// model, or `demo.toml` in the current folder.
    pub fn default_save_path(&self) -> PathBuf {
        match &self.source {
            Source::Demo => PathBuf::from(DEMO_FILE),
            Source::Toml { path, .. } => path.clone(),
            Source::Model(path) => path.with_extension("toml"),
        }
    }

    /// Saves `scene` (the edited one) to `path` as TOML; saving over the scene file itself
    /// updates the remembered text and time, so the save is not taken for an outside change.
    pub fn save(&mut self, path: &Path, scene: &Scene) -> Result<(), String> {
        let origin = match &self.source {
            Source::Demo => Origin::Memory,
            Source::Toml { path, text } => Origin::Toml { path, text },
            Source::Model(path) => Origin::Model(path),
        };
        phong_scene::save(path, scene, origin).map_err(|e| e.to_string())?;
        if self.path() == Some(path) {
            if let Ok(text) = std::fs::read_to_string(path) {
                self.source = Source::Toml {
                    path: path.to_path_buf(),
                    text,
                };
            }
            self.modified = modified(path);
        }
        Ok(())
    }

    /// At most once per [`POLL_INTERVAL`]: whether the file's modification time differs from
    /// the one loaded (then the caller reloads). The time is remembered either way, so a file
    /// that fails to parse is not reloaded again until it changes again.
    pub fn changed_on_disk(&mut self) -> bool {
        if self.checked.elapsed() < POLL_INTERVAL {
            return false;
        }
        self.checked = Instant::now();
        let Some(path) = self.path() else {
            return false;
        };
        let now = modified(path);
        if now.is_some() && now != self.modified {
            self.modified = now;
            return true;
        }
        false
    }
}

/// The modification time of `path`, if it can be read.
fn modified(path: &Path) -> Option<SystemTime> {
    std::fs::metadata(path).and_then(|m| m.modified()).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = "[[light]]\ntype = \"point\"\nposition = [0.0, 2.0, 0.0]\n";

    #[test]
    fn a_touched_file_reads_as_changed_once() {
        let dir = tempfile::tempdir().expect("temp dir");
        let path = dir.path().join("s.toml");
        std::fs::write(&path, SCENE).expect("write");
        let mut doc = Document::load(Some(&path)).expect("load");
        let later = SystemTime::now() + Duration::from_secs(5);
        std::fs::File::options()
            .write(true)
            .open(&path)
            .and_then(|f| f.set_modified(later))
            .expect("touch");
        doc.checked -= POLL_INTERVAL;
        assert!(doc.changed_on_disk());
        doc.checked -= POLL_INTERVAL;
        assert!(!doc.changed_on_disk());
    }

    #[test]
    fn saving_over_the_file_is_not_an_outside_change() {
        let dir = tempfile::tempdir().expect("temp dir");
        let path = dir.path().join("s.toml");
        std::fs::write(&path, SCENE).expect("write");
        let mut doc = Document::load(Some(&path)).expect("load");
        let scene = doc.scene.clone();
        doc.save(&path, &scene).expect("save");
        doc.checked -= POLL_INTERVAL;
        assert!(!doc.changed_on_disk());
        assert!(matches!(&doc.source, Source::Toml { text, .. } if text.contains("[[light]]")));
    }
}
