//! A bounded, seeded fuzz of the REST bodies (issue 13): valid plan and upload requests,
//! mutated — values replaced by hostile ones (huge, tiny, negative zero, wrong types, long
//! strings), keys removed or added, the bytes truncated or flipped — sent through the server's
//! router. Every answer must be a 2xx or a 4xx with an error body: never a 5xx, never a panic.
//! The cases are the same on every run (a fixed seed); a failure shrinks to a small mutation.

use std::sync::Arc;

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use tower::ServiceExt;

use crate::server::{example_request, fresh_dir, planned_uploads};

/// A hostile JSON value.
fn leaf() -> impl Strategy<Value = serde_json::Value> {
    use serde_json::json;
    prop_oneof![
        Just(json!(null)),
        any::<bool>().prop_map(|b| json!(b)),
        Just(json!(1e20)),
        Just(json!(-1e20)),
        Just(json!(1e308)),
        Just(json!(-0.0)),
        Just(json!(5e-324)),
        Just(json!(u64::MAX)),
        Just(json!(i64::MIN)),
        Just(json!(0)),
        Just(json!(-1)),
        any::<f64>()
            .prop_filter("finite", |f| f.is_finite())
            .prop_map(|f| json!(f)),
        any::<i64>().prop_map(|i| json!(i)),
        "[a-z]{0,8}".prop_map(|s| json!(s)),
        Just(json!("x".repeat(10_000))),
        Just(json!("é☃\u{0}")),
        Just(json!([])),
        Just(json!({})),
        Just(json!([[[[]]]])),
        Just(json!({"type": "box", "dimensions": [1, 2, 3]})),
    ]
}

/// One edit of a JSON document or of its bytes.
#[derive(Clone, Debug)]
enum Edit {
    /// Replace the value at the `n`-th path (every node, depth first; only the paths at most
    /// two keys deep when `shallow`, where a schema's fields are) with a leaf.
    Replace(usize, bool, serde_json::Value),
    /// Remove the key of the `n`-th path (when its parent is an object).
    Remove(usize),
    /// Add an unknown key to the `n`-th path (when it is an object).
    AddKey(usize, String),
    /// Truncate the bytes at this fraction of their length.
    Truncate(f64),
    /// Flip one byte (at this fraction of the length) to this value.
    Flip(f64, u8),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        6 => (any::<usize>(), any::<bool>(), leaf()).prop_map(|(n, s, v)| Edit::Replace(n, s, v)),
        2 => any::<usize>().prop_map(Edit::Remove),
        1 => (any::<usize>(), "[a-z]{1,6}").prop_map(|(n, k)| Edit::AddKey(n, k)),
        1 => (0.0..1.0f64).prop_map(Edit::Truncate),
        1 => (0.0..1.0f64, any::<u8>()).prop_map(|(f, b)| Edit::Flip(f, b)),
    ]
}

/// Every JSON pointer of a document, depth first.
fn pointers(v: &serde_json::Value, at: String, out: &mut Vec<String>) {
    out.push(at.clone());
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                pointers(x, format!("{at}/{k}"), out);
            }
        }
        serde_json::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                pointers(x, format!("{at}/{i}"), out);
            }
        }
        _ => {}
    }
}

/// The body after the edits.
fn apply(base: &serde_json::Value, edits: &[Edit]) -> Vec<u8> {
    let mut doc = base.clone();
    let mut raw: Option<Vec<u8>> = None;
    for e in edits {
        let mut ps = Vec::new();
        pointers(&doc, String::new(), &mut ps);
        match e {
            Edit::Replace(n, shallow, v) => {
                let near: Vec<&String> =
                    ps.iter().filter(|p| p.matches('/').count() <= 2).collect();
                let p = if *shallow {
                    near[n % near.len()]
                } else {
                    &ps[n % ps.len()]
                };
                if p.is_empty() {
                    doc = v.clone();
                } else if let Some(x) = doc.pointer_mut(p) {
                    *x = v.clone();
                }
            }
            Edit::Remove(n) => {
                let p = ps[n % ps.len()].clone();
                if let Some((parent, key)) = p.rsplit_once('/')
                    && let Some(serde_json::Value::Object(m)) = doc.pointer_mut(parent)
                {
                    m.remove(key);
                }
            }
            Edit::AddKey(n, k) => {
                let p = ps[n % ps.len()].clone();
                if let Some(serde_json::Value::Object(m)) = doc.pointer_mut(&p) {
                    m.insert(k.clone(), serde_json::json!(1));
                }
            }
            Edit::Truncate(f) => {
                let b = raw.get_or_insert_with(|| doc.to_string().into_bytes());
                let at = (*f * b.len() as f64) as usize;
                b.truncate(at);
            }
            Edit::Flip(f, byte) => {
                let b = raw.get_or_insert_with(|| doc.to_string().into_bytes());
                if !b.is_empty() {
                    let at = ((*f * b.len() as f64) as usize).min(b.len() - 1);
                    b[at] = *byte;
                }
            }
        }
    }
    raw.unwrap_or_else(|| doc.to_string().into_bytes())
}

fn fuzz(
    name: &str,
    path: &'static str,
    base: serde_json::Value,
    cases: u32,
    seed: u8,
    router: axum::Router,
    rt: &tokio::runtime::Runtime,
) {
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner = TestRunner::new_with_rng(
        config,
        TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]),
    );
    let statuses = std::cell::RefCell::new(std::collections::BTreeMap::<u16, u32>::new());
    let result = runner.run(&proptest::collection::vec(edit(), 1..4), |edits| {
        let body = apply(&base, &edits);
        let req = axum::http::Request::builder()
            .method("POST")
            .uri(path)
            .header("content-type", "application/json")
            .header("content-length", body.len())
            .body(axum::body::Body::from(body.clone()))
            .unwrap();
        let r = rt.block_on(router.clone().oneshot(req)).unwrap();
        let status = r.status().as_u16();
        let bytes = rt
            .block_on(axum::body::to_bytes(r.into_body(), usize::MAX))
            .unwrap();
        *statuses.borrow_mut().entry(status).or_default() += 1;
        prop_assert!(
            status < 500,
            "{status} for {}: {}",
            String::from_utf8_lossy(&body)
                .chars()
                .take(400)
                .collect::<String>(),
            String::from_utf8_lossy(&bytes)
        );
        let v: serde_json::Value = serde_json::from_slice(&bytes)
            .map_err(|e| TestCaseError::fail(format!("not json: {e}")))?;
        if status >= 400 {
            prop_assert!(v["error"]["code"].is_string() && v["error"]["message"].is_string());
        }
        Ok(())
    });
    println!("{name}: {cases} cases, statuses {:?}", statuses.borrow());
    if let Err(e) = result {
        panic!("{name}: {e}");
    }
}

#[test]
fn fuzzed_plan_and_upload_bodies_never_get_a_5xx() {
    let sc = scene::Scenario::from_assets(&aad_tests::assets()).unwrap();
    let robot = Arc::new(robot::Robot::hiro(&aad_tests::assets()).unwrap());
    let (upload, _) = planned_uploads(&sc, &robot, 5100, 1).remove(0);
    let upload = serde_json::to_value(wire::rest::UploadRequest {
        entries: vec![upload],
        idempotency_key: None,
    })
    .unwrap();
    // Every optional field present, so that each can be mutated.
    let home = robot.named_pose("home").unwrap().to_vec();
    let plan = serde_json::to_value(wire::rest::PlanRequest {
        mode: Some(wire::rest::Mode::Verified),
        start: Some(home),
        seed: Some(7),
        deadline: Some(0.05),
        ..example_request()
    })
    .unwrap();
    let rt = tokio::runtime::Runtime::new().unwrap();
    let config = server::Config {
        data_dir: fresh_dir("fuzz"),
        assets_dir: aad_tests::assets(),
        seed_entries: 1,
        // Plans from scratch are cut short: the fuzz is about input handling.
        deadline: std::time::Duration::from_millis(50),
        ..server::Config::default()
    };
    let state = Arc::new(server::open_state(config).unwrap());
    server::seed(&state).unwrap();
    let router = server::http::router(state);
    fuzz("plan", "/v1/plan", plan, 2000, 1, router.clone(), &rt);
    fuzz("upload", "/v1/action-data", upload, 1000, 2, router, &rt);
}
