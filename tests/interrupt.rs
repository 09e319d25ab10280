//! Ctrl-C during a long sweep: the process stops with exit code 130, writes no
//! output, and leaves an earlier file of the same name intact. The signal is
//! sent once the sweep reports (its progress drawn as log lines,
//! `GWIMPACT_PROGRESS=always`) that impacts are being computed, and every wait
//! is bounded: a sweep that never starts or never stops fails the test.

#[cfg(unix)]
#[test]
fn ctrl_c_stops_a_sweep_and_keeps_the_previous_output() {
    use std::io::BufRead;
    use std::process::{Command, Stdio};
    use std::sync::mpsc;
    use std::time::{Duration, Instant};
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rows.csv");
    std::fs::write(&out, "previous\n").unwrap();
    // 300000 impacts take tens of seconds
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
        .env("GWIMPACT_PROGRESS", "always")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let (tx, rx) = mpsc::channel();
    let stderr = child.stderr.take().unwrap();
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stderr)
            .lines()
            .map_while(Result::ok)
        {
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    // ready: a progress line "sweep [...] k/900000" with k >= 1
    let started = Instant::now();
    let computing = |line: &str| {
        line.starts_with("sweep [")
            && line
                .split_once("] ")
                .and_then(|(_, rest)| rest.split('/').next()?.parse::<u64>().ok())
                .is_some_and(|k| k >= 1)
    };
    loop {
        let left = Duration::from_secs(60).saturating_sub(started.elapsed());
        match rx.recv_timeout(left) {
            Ok(line) if computing(&line) => break,
            Ok(_) => {}
            Err(_) => {
                let _ = child.kill();
                panic!("the sweep reported no computed impact within 60 s");
            }
        }
    }
    let sent = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    let stopping = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if stopping.elapsed() > Duration::from_secs(20) {
            let _ = child.kill();
            panic!("the sweep did not stop within 20 s of Ctrl-C");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    assert_eq!(status.code(), Some(130));
    let said: Vec<String> = rx.try_iter().collect();
    assert!(
        said.iter()
            .any(|l| l.starts_with("interrupted: no output written")),
        "{said:?}"
    );
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "previous\n");
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(leftovers.len(), 1, "no temporary file left: {leftovers:?}");
}
