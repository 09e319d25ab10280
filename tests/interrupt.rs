//! Ctrl-C during a long sweep: the process stops with exit code 130, writes no
//! output, and leaves an earlier file of the same name intact.

#[cfg(unix)]
#[test]
fn ctrl_c_stops_a_sweep_and_keeps_the_previous_output() {
    use std::process::{Command, Stdio};
    use std::time::{Duration, Instant};
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rows.csv");
    std::fs::write(&out, "previous\n").unwrap();
    // 300000 impacts take tens of seconds; the signal comes after one.
    let mut child = Command::new(env!("CARGO_BIN_EXE_gwimpact"))
        .args([
            "sweep",
            "--surface",
            "all",
            "--v-min",
            "0.001",
            "--v-max",
            "1",
            "--points",
            "300000",
            "--log",
            "--out",
        ])
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_secs(1));
    let sent = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    let started = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        assert!(
            started.elapsed() < Duration::from_secs(20),
            "the sweep did not stop"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    assert_eq!(status.code(), Some(130));
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "previous\n");
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(leftovers.len(), 1, "no temporary file left: {leftovers:?}");
}
