//! The harness every CLI test uses, after ripgrep's `tests/util.rs`: a fresh folder per test
//! ([`Dir`]), the built `prismtext` binary run in it ([`TestCommand`]), and what it did
//! ([`Outcome`]: exit code, stdout, stderr) checked with messages that show its output.

// Each test file compiles this module as its own crate and uses only part of it.
#![allow(dead_code)]

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A fresh, empty folder for one test, removed when the test passes (kept for inspection when it
/// fails).
pub struct Dir {
    root: PathBuf,
}

impl Dir {
    /// A fresh folder for the test `name`: `$TMP/prismtext-tests/<test file>-<name>-<pid>`.
    pub fn new(name: &str) -> Dir {
        let root = std::env::temp_dir().join("prismtext-tests").join(format!(
            "{}-{name}-{}",
            env!("CARGO_CRATE_NAME"),
            std::process::id()
        ));
        if root.exists() {
            std::fs::remove_dir_all(&root).unwrap_or_else(|e| panic!("{}: {e}", root.display()));
        }
        std::fs::create_dir_all(&root).unwrap_or_else(|e| panic!("{}: {e}", root.display()));
        Dir { root }
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        &self.root
    }

    /// A path inside the folder (the file need not exist).
    pub fn join(&self, rel: impl AsRef<Path>) -> PathBuf {
        self.root.join(rel)
    }

    /// Writes `contents` to `rel` inside the folder (creating its parent folders) and returns its
    /// path.
    pub fn create(&self, rel: impl AsRef<Path>, contents: impl AsRef<[u8]>) -> PathBuf {
        let p = self.root.join(rel);
        if let Some(parent) = p.parent() {
            std::fs::create_dir_all(parent).unwrap_or_else(|e| panic!("{}: {e}", parent.display()));
        }
        std::fs::write(&p, contents).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        p
    }

    /// Copies the file `from` into the folder under its own name and returns the copy's path.
    pub fn copy_in(&self, from: &Path) -> PathBuf {
        let name = from.file_name().expect("a file name");
        let to = self.root.join(name);
        std::fs::copy(from, &to).unwrap_or_else(|e| panic!("{}: {e}", from.display()));
        to
    }

    /// The names of the files in the folder, sorted.
    pub fn file_names(&self) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(&self.root)
            .unwrap_or_else(|e| panic!("{}: {e}", self.root.display()))
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    /// `prismtext` with this folder as its working directory.
    pub fn command(&self) -> TestCommand {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_prismtext"));
        cmd.current_dir(&self.root);
        // Fonts are looked up in the repository's fonts/, not wherever the caller's
        // environment points.
        cmd.env_remove("PRISMTEXT_DATA");
        TestCommand { cmd }
    }
}

impl Drop for Dir {
    fn drop(&mut self) {
        if !std::thread::panicking() {
            let _ = std::fs::remove_dir_all(&self.root);
        }
    }
}

/// One run of the `prismtext` binary being put together.
pub struct TestCommand {
    cmd: Command,
}

impl TestCommand {
    /// Adds an argument.
    pub fn arg(&mut self, arg: impl AsRef<OsStr>) -> &mut Self {
        self.cmd.arg(arg);
        self
    }

    /// Adds arguments.
    pub fn args<I, S>(&mut self, args: I) -> &mut Self
    where
        I: IntoIterator<Item = S>,
        S: AsRef<OsStr>,
    {
        self.cmd.args(args);
        self
    }

    /// Runs the binary to its end, whatever its exit code.
    pub fn run(&mut self) -> Outcome {
        let out = self
            .cmd
            .output()
            .unwrap_or_else(|e| panic!("cannot run {:?}: {e}", self.cmd));
        Outcome {
            command: format!("{:?}", self.cmd),
            code: out.status.code(),
            stdout: String::from_utf8(out.stdout).expect("stdout is UTF-8"),
            stderr: String::from_utf8(out.stderr).expect("stderr is UTF-8"),
        }
    }

    /// Runs the binary and asserts that it exits with `code`.
    #[track_caller]
    pub fn assert_exit(&mut self, code: i32) -> Outcome {
        let o = self.run();
        assert_eq!(o.code, Some(code), "exit code\n{o}");
        o
    }

    /// Runs the binary and asserts that it succeeds (exit 0).
    #[track_caller]
    pub fn assert_ok(&mut self) -> Outcome {
        self.assert_exit(0)
    }
}

/// What a run did.
pub struct Outcome {
    /// The command line, for messages.
    pub command: String,
    /// The exit code (`None` when ended by a signal).
    pub code: Option<i32>,
    /// Everything written to stdout.
    pub stdout: String,
    /// Everything written to stderr.
    pub stderr: String,
}

impl Outcome {
    /// Asserts that stdout contains every one of `needles`.
    #[track_caller]
    pub fn assert_stdout_has(&self, needles: &[&str]) -> &Self {
        for n in needles {
            assert!(self.stdout.contains(n), "stdout lacks {n:?}\n{self}");
        }
        self
    }

    /// Asserts that stderr contains every one of `needles`.
    #[track_caller]
    pub fn assert_stderr_has(&self, needles: &[&str]) -> &Self {
        for n in needles {
            assert!(self.stderr.contains(n), "stderr lacks {n:?}\n{self}");
        }
        self
    }

    /// stdout read as JSON lines, one value per line.
    pub fn json_lines(&self) -> Vec<serde_json::Value> {
        self.stdout
            .lines()
            .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}\n{self}")))
            .collect()
    }

    /// stdout read as one JSON document.
    pub fn json(&self) -> serde_json::Value {
        serde_json::from_str(&self.stdout).unwrap_or_else(|e| panic!("{e}\n{self}"))
    }
}

impl std::fmt::Display for Outcome {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "command: {}\nexit: {:?}\n--- stdout\n{}\n--- stderr\n{}",
            self.command, self.code, self.stdout, self.stderr
        )
    }
}

/// The path as a `&str` (the tests' paths are UTF-8).
pub fn s(p: &Path) -> &str {
    p.to_str().expect("a UTF-8 path")
}
