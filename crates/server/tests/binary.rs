//! The `aad-server` binary itself: flags and their environment twins, the loopback rule, a plan
//! through the thin client, and a clean exit on SIGTERM.

#![allow(clippy::unwrap_used)]

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_aad-server"))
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
fn serves_a_plan_and_exits_cleanly_on_sigterm() {
    let dir = std::env::temp_dir().join(format!("aad-bin-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut child = bin()
        // Flags through their environment twins.
        .env("AAD_DATA_DIR", &dir)
        .env("AAD_HTTP_ADDR", "127.0.0.1:0")
        .env("AAD_GRPC_ADDR", "127.0.0.1:0")
        .env("AAD_SEED_ENTRIES", "2")
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The bound ports, from the one stable line the server prints.
    let mut lines = BufReader::new(child.stderr.take().unwrap()).lines();
    let t0 = Instant::now();
    let (http, grpc) = loop {
        let line = lines.next().expect("the server stopped").unwrap();
        if let Some(rest) = line.strip_prefix("aad-server listening: ") {
            let mut it = rest.split(' ');
            let h = it.next().unwrap().trim_start_matches("http=").to_string();
            let g = it.next().unwrap().trim_start_matches("grpc=").to_string();
            break (h, g);
        }
        assert!(t0.elapsed() < Duration::from_secs(60));
    };
    std::thread::spawn(move || for _ in lines {}); // keep draining stderr
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let c = client::Client::http(&format!("http://{http}"));
        while c
            .raw("GET", "/readyz", None)
            .await
            .map(|r| r.0)
            .unwrap_or(0)
            != 200
        {
            assert!(t0.elapsed() < Duration::from_secs(120), "not ready");
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        let stats = c.stats().await.unwrap();
        assert_eq!(stats["index"]["entries"], 2, "{stats}");
        let g = client::Client::grpc(&format!("http://{grpc}")).unwrap();
        assert_eq!(g.stats().await.unwrap()["index"]["entries"], 2);
    });
    // SIGTERM: a clean exit.
    let pid = child.id().to_string();
    assert!(
        Command::new("kill")
            .args(["-TERM", &pid])
            .status()
            .unwrap()
            .success()
    );
    let t1 = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            assert!(status.success(), "{status}");
            break;
        }
        assert!(
            t1.elapsed() < Duration::from_secs(30),
            "no exit after SIGTERM"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}
