//! Request counters and latencies, for `/v1/stats` and Prometheus' `/metrics`.

use std::collections::BTreeMap;
use std::sync::Mutex;
use std::time::Duration;

/// Latency histogram bucket bounds (seconds).
const BUCKETS: [f64; 12] = [
    0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.5, 2.0,
];

/// The most recent latencies kept for percentiles.
const WINDOW: usize = 10_000;

#[derive(Default)]
struct Inner {
    by_outcome: BTreeMap<String, u64>,
    buckets: [u64; BUCKETS.len()],
    count: u64,
    sum: f64,
    recent: std::collections::VecDeque<f64>,
}

/// Plan request counters, connections and panics.
#[derive(Default)]
pub struct Metrics {
    inner: Mutex<Inner>,
    connections: Mutex<Connections>,
    panics: std::sync::atomic::AtomicU64,
    in_flight: std::sync::atomic::AtomicU64,
}

#[derive(Default)]
struct Connections {
    open: u64,
    accepted: u64,
    refused: u64,
    closed: BTreeMap<&'static str, u64>,
}

impl Metrics {
    fn conns(&self) -> std::sync::MutexGuard<'_, Connections> {
        self.connections
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    /// A connection was accepted.
    pub fn connection_opened(&self) {
        let mut c = self.conns();
        c.open += 1;
        c.accepted += 1;
    }

    /// A connection ended.
    pub fn connection_closed(&self, why: crate::serve::Closed) {
        let mut c = self.conns();
        c.open = c.open.saturating_sub(1);
        *c.closed.entry(why.name()).or_default() += 1;
    }

    /// A connection was refused at the connection limit.
    pub fn connection_refused(&self) {
        self.conns().refused += 1;
    }

    /// A handler panicked (answered 500 / `INTERNAL`).
    pub fn panicked(&self) {
        self.panics
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }

    /// A request (any route, either port) began; [`Metrics::request_finished`] when answered.
    pub fn request_started(&self) {
        self.in_flight
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }

    /// A request was answered (or failed).
    pub fn request_finished(&self) {
        self.in_flight
            .fetch_sub(1, std::sync::atomic::Ordering::Relaxed);
    }

    /// Requests being answered now (both ports).
    pub fn requests_in_flight(&self) -> u64 {
        self.in_flight.load(std::sync::atomic::Ordering::Relaxed)
    }

    /// Panics so far.
    pub fn panics(&self) -> u64 {
        self.panics.load(std::sync::atomic::Ordering::Relaxed)
    }

    /// Records one plan request's outcome name (or error code) and latency.
    pub fn record_plan(&self, outcome: &str, latency: Duration) {
        let s = latency.as_secs_f64();
        let mut m = self
            .inner
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        *m.by_outcome.entry(outcome.to_string()).or_default() += 1;
        for (b, bound) in m.buckets.iter_mut().zip(BUCKETS) {
            if s <= bound {
                *b += 1;
            }
        }
        m.count += 1;
        m.sum += s;
        if m.recent.len() == WINDOW {
            m.recent.pop_front();
        }
        m.recent.push_back(s);
    }

    /// Counts by outcome and latency percentiles of the last 10,000 requests (seconds).
    pub fn summary(&self) -> serde_json::Value {
        let m = self
            .inner
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let mut v: Vec<f64> = m.recent.iter().copied().collect();
        v.sort_by(f64::total_cmp);
        let pct = |p: f64| {
            (!v.is_empty())
                .then(|| v[((p / 100.0 * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1])
        };
        let c = self.conns();
        serde_json::json!({
            "plan": {
                "count": m.count,
                "by_outcome": m.by_outcome,
                "latency_p50": pct(50.0),
                "latency_p90": pct(90.0),
                "latency_p99": pct(99.0),
            },
            "connections": {
                "open": c.open,
                "accepted": c.accepted,
                "refused": c.refused,
                "closed": c.closed,
            },
            "panics": self.panics(),
        })
    }

    /// The Prometheus text exposition.
    pub fn prometheus(&self, entries: usize, in_flight: usize) -> String {
        let m = self
            .inner
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let mut out = String::new();
        out.push_str("# HELP aad_plan_requests_total Plan requests by outcome.\n");
        out.push_str("# TYPE aad_plan_requests_total counter\n");
        for (k, n) in &m.by_outcome {
            out.push_str(&format!("aad_plan_requests_total{{outcome=\"{k}\"}} {n}\n"));
        }
        out.push_str("# HELP aad_plan_latency_seconds Plan request latency.\n");
        out.push_str("# TYPE aad_plan_latency_seconds histogram\n");
        for (b, bound) in m.buckets.iter().zip(BUCKETS) {
            out.push_str(&format!(
                "aad_plan_latency_seconds_bucket{{le=\"{bound}\"}} {b}\n"
            ));
        }
        out.push_str(&format!(
            "aad_plan_latency_seconds_bucket{{le=\"+Inf\"}} {}\naad_plan_latency_seconds_sum {}\naad_plan_latency_seconds_count {}\n",
            m.count, m.sum, m.count
        ));
        out.push_str("# HELP aad_index_entries Entries in the in-memory index.\n");
        out.push_str("# TYPE aad_index_entries gauge\n");
        out.push_str(&format!("aad_index_entries {entries}\n"));
        out.push_str("# HELP aad_plan_in_flight Plan requests being answered.\n");
        out.push_str("# TYPE aad_plan_in_flight gauge\n");
        out.push_str(&format!("aad_plan_in_flight {in_flight}\n"));
        drop(m);
        let c = self.conns();
        out.push_str("# HELP aad_connections_open Open client connections (both ports).\n");
        out.push_str("# TYPE aad_connections_open gauge\n");
        out.push_str(&format!("aad_connections_open {}\n", c.open));
        out.push_str("# HELP aad_connections_accepted_total Connections accepted.\n");
        out.push_str("# TYPE aad_connections_accepted_total counter\n");
        out.push_str(&format!("aad_connections_accepted_total {}\n", c.accepted));
        out.push_str(
            "# HELP aad_connections_refused_total Connections closed at once: the connection limit.\n",
        );
        out.push_str("# TYPE aad_connections_refused_total counter\n");
        out.push_str(&format!("aad_connections_refused_total {}\n", c.refused));
        out.push_str("# HELP aad_connections_closed_total Connections ended, by reason.\n");
        out.push_str("# TYPE aad_connections_closed_total counter\n");
        for (k, n) in &c.closed {
            out.push_str(&format!(
                "aad_connections_closed_total{{reason=\"{k}\"}} {n}\n"
            ));
        }
        out.push_str("# HELP aad_requests_in_flight Requests being answered (both ports).\n");
        out.push_str("# TYPE aad_requests_in_flight gauge\n");
        out.push_str(&format!(
            "aad_requests_in_flight {}\n",
            self.requests_in_flight()
        ));
        out.push_str("# HELP aad_panics_total Handlers that panicked (answered 500 / INTERNAL).\n");
        out.push_str("# TYPE aad_panics_total counter\n");
        out.push_str(&format!("aad_panics_total {}\n", self.panics()));
        out
    }
}
