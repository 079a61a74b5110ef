//! One server per SQLite file: an exclusive advisory lock (`flock`) on the
//! database file itself, held for the life of the process.
//!
//! SQLite's own locks only serialise transactions: two servers on one file
//! would each re-queue the other's running jobs at start-up and solve them
//! twice. The lock is taken on the file, not on a name of it, so every
//! alias — a symlink, a path through `..`, a hard link — meets the same
//! lock. `flock` locks belong to the open file description, so the kernel
//! releases this one when the process dies, however it dies (no stale lock
//! after a SIGKILL). (On Linux, `flock` and the POSIX locks SQLite takes do
//! not interact, on local file systems; SQLite's WAL mode needs a local
//! file system anyway.)
//!
//! Beside the real file (the path resolved), `<file>.lock` holds the
//! owner's pid for the message, and is locked too, so that a server of a
//! release that locked only that file is refused as well.

use std::fs::{File, OpenOptions};
use std::io::{ErrorKind, Read, Seek, SeekFrom, Write};
use std::os::fd::AsRawFd;
use std::path::{Path, PathBuf};

/// Why the lock could not be taken.
#[derive(Debug, thiserror::Error)]
pub enum LockError {
    #[error(
        "database {db}{given} is in use by another edlopt serve (pid {pid}; lock {lock}): \
         one server per SQLite file"
    )]
    InUse {
        /// The file, its path resolved.
        db: String,
        /// ` (given as …)` when the path given was another name of it.
        given: String,
        lock: String,
        pid: String,
    },
    #[error("cannot lock database {db}: {source}")]
    Io {
        db: String,
        #[source]
        source: std::io::Error,
    },
}

/// The held lock; released when dropped (or when the process ends).
///
/// The database file's descriptor stays open as long as this lives, and is
/// dropped after the store is closed: closing any descriptor of a file
/// drops every POSIX lock the process holds on it, SQLite's included.
#[derive(Debug)]
pub struct DbLock {
    _db: File,
    _pid_file: File,
    path: PathBuf,
}

/// Whether `flock` refused because another description holds the lock.
fn try_flock(file: &File) -> std::io::Result<bool> {
    // SAFETY: flock on a valid, open descriptor; no memory is involved.
    let rc = unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) };
    if rc == 0 {
        return Ok(true);
    }
    let err = std::io::Error::last_os_error();
    if err.raw_os_error() == Some(libc::EWOULDBLOCK) {
        Ok(false)
    } else {
        Err(err)
    }
}

impl DbLock {
    /// The pid file of a database: `<database>.lock` beside it.
    pub fn path_for(db: &Path) -> PathBuf {
        let mut name = db.as_os_str().to_owned();
        name.push(".lock");
        PathBuf::from(name)
    }

    /// Take the lock of the file `db` names (creating it empty if it does
    /// not exist; SQLite takes an empty file for an empty database),
    /// without waiting.
    pub fn acquire(db: &Path) -> Result<DbLock, LockError> {
        let io = |source| LockError::Io {
            db: db.display().to_string(),
            source,
        };
        match OpenOptions::new().write(true).create_new(true).open(db) {
            Ok(_) => {}
            Err(e) if e.kind() == ErrorKind::AlreadyExists => {}
            Err(e) => return Err(io(e)),
        }
        let real = std::fs::canonicalize(db).map_err(io)?;
        let pid_path = Self::path_for(&real);
        let in_use = |pid: Option<String>| LockError::InUse {
            db: real.display().to_string(),
            given: if std::path::absolute(db).is_ok_and(|a| a == real) {
                String::new()
            } else {
                format!(" (given as {})", db.display())
            },
            lock: pid_path.display().to_string(),
            pid: pid
                .filter(|p| !p.is_empty())
                .unwrap_or_else(|| "unknown".into()),
        };
        let file = File::open(&real).map_err(io)?;
        if !try_flock(&file).map_err(io)? {
            // Its holder may have reached it by another name (a hard link):
            // then its pid file is elsewhere.
            let pid = std::fs::read_to_string(&pid_path)
                .ok()
                .map(|s| s.trim().to_string());
            return Err(in_use(pid));
        }
        let mut pid_file = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&pid_path)
            .map_err(io)?;
        if !try_flock(&pid_file).map_err(io)? {
            let mut pid = String::new();
            let _ = pid_file.read_to_string(&mut pid);
            return Err(in_use(Some(pid.trim().to_string())));
        }
        pid_file.set_len(0).map_err(io)?;
        pid_file.seek(SeekFrom::Start(0)).map_err(io)?;
        write!(pid_file, "{}", std::process::id()).map_err(io)?;
        pid_file.flush().map_err(io)?;
        Ok(DbLock {
            _db: file,
            _pid_file: pid_file,
            path: real,
        })
    }

    /// The database file locked, its path resolved.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refused(db: &Path) -> (String, String) {
        match DbLock::acquire(db) {
            Err(LockError::InUse { pid, given, .. }) => (pid, given),
            other => panic!("expected InUse, got {other:?}"),
        }
    }

    #[test]
    fn a_second_lock_on_the_same_file_is_refused_until_the_first_is_dropped() {
        let dir = tempfile::tempdir().unwrap();
        let db = dir.path().join("jobs.db");
        let first = DbLock::acquire(&db).unwrap();
        // A second open file description in the same process conflicts too.
        assert_eq!(refused(&db).0, std::process::id().to_string());
        drop(first);
        DbLock::acquire(&db).unwrap();
    }

    #[test]
    fn every_other_name_of_a_locked_file_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let db = dir.path().join("jobs.db");
        std::fs::create_dir(dir.path().join("x")).unwrap();
        let link = dir.path().join("alias.db");
        std::os::unix::fs::symlink(&db, &link).unwrap();
        let hard = dir.path().join("hard.db");
        let _first = DbLock::acquire(&db).unwrap();
        std::fs::hard_link(&db, &hard).unwrap();
        let me = std::process::id().to_string();
        let (pid, given) = refused(&link);
        assert_eq!(pid, me);
        assert!(given.contains("alias.db"), "{given}");
        assert_eq!(refused(&dir.path().join("x/../jobs.db")).0, me);
        // A hard link is the same file under another path: refused, though
        // the holder's pid file is under the other name.
        assert_eq!(refused(&hard).0, "unknown");
        assert!(
            !DbLock::path_for(&hard).exists(),
            "a refused lock leaves no pid file"
        );
    }
}
