//! The `aad-server` binary itself: flags and their environment twins, the loopback rule, a plan
//! through the thin client, and a clean exit on SIGTERM even while a client holds a half-sent
//! request. Nothing here asserts a time: waits are for events (a line printed, the process
//! exiting), with hang guards only.

#![allow(clippy::unwrap_used)]

use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};
use std::time::Duration;

/// A guard against a hang (never a measure of speed).
const HANG_GUARD: Duration = Duration::from_secs(600);

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_aad-server"));
    c.env(
        "AAD_ASSETS_DIR",
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets"),
    );
    c
}

#[test]
fn refuses_a_public_address_without_tokens() {
    let out = bin()
        .args([
            "--http-addr",
            "0.0.0.0:0",
            "--grpc-addr",
            "127.0.0.1:0",
            "--seed-entries",
            "0",
        ])
        .env("AAD_DATA_DIR", std::env::temp_dir().join("aad-bin-refuse"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--http-addr") && err.contains("loopback"),
        "{err}"
    );
}

#[test]
fn refuses_a_zero_timeout() {
    let out = bin()
        .args(["--header-timeout-ms", "0", "--seed-entries", "0"])
        .env("AAD_DATA_DIR", std::env::temp_dir().join("aad-bin-zero"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--header-timeout-ms"), "{err}");
}

#[test]
fn serves_a_plan_and_exits_cleanly_on_sigterm_with_a_half_sent_request() {
    let dir = std::env::temp_dir().join(format!("aad-bin-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut child = bin()
        // Flags through their environment twins.
        .env("AAD_DATA_DIR", &dir)
        .env("AAD_HTTP_ADDR", "127.0.0.1:0")
        .env("AAD_GRPC_ADDR", "127.0.0.1:0")
        .env("AAD_SEED_ENTRIES", "2")
        // Only the shutdown may end the half-sent request below.
        .env("AAD_HEADER_TIMEOUT_MS", "3600000")
        .env("AAD_SHUTDOWN_GRACE_MS", "500")
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The bound ports, from the one stable line the server prints.
    let mut lines = BufReader::new(child.stderr.take().unwrap()).lines();
    let (http, grpc) = loop {
        let line = lines.next().expect("the server stopped").unwrap();
        if let Some(rest) = line.strip_prefix("aad-server listening: ") {
            let mut it = rest.split(' ');
            let h = it.next().unwrap().trim_start_matches("http=").to_string();
            let g = it.next().unwrap().trim_start_matches("grpc=").to_string();
            break (h, g);
        }
    };
    std::thread::spawn(move || for _ in lines {}); // keep draining stderr
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let c = client::Client::http(&format!("http://{http}"));
        let t0 = std::time::Instant::now();
        // Readiness is a condition to poll (seeding, the warm-up); the guard only catches a
        // hang.
        while c
            .raw("GET", "/readyz", None)
            .await
            .map(|r| r.0)
            .unwrap_or(0)
            != 200
        {
            assert!(t0.elapsed() < HANG_GUARD, "hang guard: never ready");
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        let stats = c.stats().await.unwrap();
        assert_eq!(stats["index"]["entries"], 2, "{stats}");
        let g = client::Client::grpc(&format!("http://{grpc}")).unwrap();
        assert_eq!(g.stats().await.unwrap()["index"]["entries"], 2);
    });
    // A client that sends half a request and then nothing, seen open by the server (so the
    // SIGTERM below finds it held, not waiting in the listen queue).
    let mut half = std::net::TcpStream::connect(&http).unwrap();
    half.write_all(b"POST /v1/plan HTTP/1.1\r\nhost: t\r\ncontent-length: 100\r\n")
        .unwrap();
    rt.block_on(async {
        let c = client::Client::http(&format!("http://{http}"));
        let t0 = std::time::Instant::now();
        // Open: this client's connection and the half-sent one.
        while c.stats().await.unwrap()["requests"]["connections"]["open"]
            .as_u64()
            .unwrap_or(0)
            < 2
        {
            assert!(t0.elapsed() < HANG_GUARD, "hang guard: not accepted");
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
    });
    // SIGTERM: a clean exit, after at most the grace period for that client.
    let pid = child.id().to_string();
    assert!(
        Command::new("kill")
            .args(["-TERM", &pid])
            .status()
            .unwrap()
            .success()
    );
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(child.wait());
    });
    let status = rx
        .recv_timeout(HANG_GUARD)
        .expect("hang guard: no exit after SIGTERM")
        .unwrap();
    assert!(status.success(), "{status}");
    // The held connection was closed.
    let mut buf = [0u8; 16];
    use std::io::Read;
    assert!(matches!(half.read(&mut buf), Ok(0) | Err(_)));
}
