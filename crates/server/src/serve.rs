//! Connections, for both ports: the accept loop, the connection limit, the timeouts, request ids,
//! panics, and the shutdown with a grace period. axum and tonic each bring a router; neither's
//! own `serve` bounds how long a client may take, so both are served here on hyper directly.
//!
//! A connection is closed when
//! - its first request has not arrived [`Timeouts::header`] after it was accepted (covers a
//!   client that sends nothing, an incomplete HTTP/1.1 head, an HTTP/2 client that never sends
//!   its preface or a request);
//! - over HTTP/1.1, a request head that has begun (its first byte) is not complete
//!   [`Timeouts::header`] later;
//! - no request has been in flight for [`Timeouts::idle`] (keep-alive connections; an HTTP/2
//!   connection gets a GOAWAY);
//! - over HTTP/2, the client does not answer a keep-alive PING within [`Timeouts::keepalive`];
//! - a request body stalls: no frame for [`Timeouts::body`] ([`IdleBody`]; REST bodies are also
//!   bounded as a whole by the same time in `http::JsonBody`).
//!
//! Beyond [`Timeouts::max_connections`] open connections (both ports together), a new one is
//! closed at once and counted. On shutdown the listeners stop accepting, every connection is
//! asked to finish (HTTP/1.1: after its request in flight; HTTP/2: GOAWAY), and whatever is
//! still open after [`Timeouts::grace`] is closed.
//!
//! Every request gets an id (`x-request-id`: the client's when it sends a short printable one,
//! else a new one), echoed in the response; a handler that panics answers 500 / `INTERNAL` with
//! that id, and the panic is logged and counted (`aad_panics_total`). The connection lives on.

use std::convert::Infallible;
use std::future::Future;
use std::io;
use std::pin::Pin;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::task::{Context, Poll};
use std::time::Duration;

use axum::http::{HeaderValue, Request, Response};
use bytes::Bytes;
use futures_util::FutureExt;
use hyper::body::{Body, Frame, Incoming, SizeHint};
use hyper_util::rt::{TokioExecutor, TokioIo, TokioTimer};
use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::{Notify, Semaphore, watch};
use tokio::task::JoinSet;
use tokio::time::Instant;
use tower::ServiceExt;

use crate::metrics::Metrics;

/// The connection limits and timeouts (flags of `aad-server`, see the README).
#[derive(Clone, Copy, Debug)]
pub struct Timeouts {
    /// A request head (and a new connection's first request) must arrive within this.
    pub header: Duration,
    /// A request body may stall this long between frames (REST: and take this long in all).
    pub body: Duration,
    /// A connection with no request in flight is closed after this.
    pub idle: Duration,
    /// HTTP/2 keep-alive PING interval.
    pub keepalive_interval: Duration,
    /// An HTTP/2 PING not answered within this closes the connection.
    pub keepalive: Duration,
    /// Most open connections, both ports together.
    pub max_connections: usize,
    /// How long in-flight requests may take to finish at shutdown.
    pub grace: Duration,
}

impl Default for Timeouts {
    fn default() -> Self {
        Timeouts {
            header: Duration::from_secs(10),
            body: Duration::from_secs(30),
            idle: Duration::from_secs(60),
            keepalive_interval: Duration::from_secs(20),
            keepalive: Duration::from_secs(10),
            max_connections: 1024,
            grace: Duration::from_secs(10),
        }
    }
}

/// Which protocols a port speaks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Protocols {
    /// HTTP/1.1, and HTTP/2 with prior knowledge (REST).
    Auto,
    /// HTTP/2 only (gRPC).
    Http2,
}

/// The request id of the request being handled (set around every handler).
pub fn request_id() -> Option<String> {
    REQUEST_ID.try_with(Clone::clone).ok()
}

tokio::task_local! {
    static REQUEST_ID: String;
}

/// A new request id: a prefix per process (from the start time in nanoseconds and the process
/// id, so two runs are unlikely to share it) and a counter (unique within the process).
fn new_request_id() -> String {
    static NEXT: AtomicU64 = AtomicU64::new(0);
    static BASE: std::sync::OnceLock<u64> = std::sync::OnceLock::new();
    let base = *BASE.get_or_init(|| {
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos() as u64)
            .unwrap_or(0);
        nanos ^ (u64::from(std::process::id()) << 40)
    });
    format!("{base:016x}-{:x}", NEXT.fetch_add(1, Ordering::Relaxed))
}

/// The client's `x-request-id` when it is 1–64 printable ASCII characters, else a new one.
fn request_id_of<B>(req: &Request<B>) -> String {
    req.headers()
        .get("x-request-id")
        .and_then(|v| v.to_str().ok())
        .filter(|s| (1..=64).contains(&s.len()) && s.bytes().all(|b| b.is_ascii_graphic()))
        .map(str::to_string)
        .unwrap_or_else(new_request_id)
}

/// What a panicking handler answers, per port (`request id → response`).
pub type PanicResponse<B> = fn(&str) -> Response<B>;

/// Serves `service` on `listener` until `stop` turns true, then drains as the module doc says.
/// `permits` bounds the open connections (shared by both ports).
#[allow(clippy::too_many_arguments)]
pub async fn serve_connections<S, B>(
    port: &'static str,
    listener: TcpListener,
    service: S,
    protocols: Protocols,
    timeouts: Timeouts,
    permits: Arc<Semaphore>,
    metrics: Arc<Metrics>,
    on_panic: PanicResponse<B>,
    mut stop: watch::Receiver<bool>,
) -> io::Result<()>
where
    S: tower::Service<Request<IdleBody>, Response = Response<B>, Error = Infallible>
        + Clone
        + Send
        + 'static,
    S::Future: Send + 'static,
    B: Body<Data = Bytes> + Send + Unpin + 'static,
    B::Error: Into<Box<dyn std::error::Error + Send + Sync>>,
{
    let mut connections = JoinSet::new();
    let for_connections = stop.clone();
    loop {
        tokio::select! {
            accepted = listener.accept() => {
                let (stream, peer) = match accepted {
                    Ok(a) => a,
                    Err(e) => {
                        // Out of file descriptors and the like: wait a little, keep serving.
                        tracing::warn!(port, "accept failed: {e}");
                        tokio::time::sleep(Duration::from_millis(50)).await;
                        continue;
                    }
                };
                let Ok(permit) = permits.clone().try_acquire_owned() else {
                    metrics.connection_refused();
                    tracing::debug!(port, %peer, "connection limit reached: closed");
                    drop(stream);
                    continue;
                };
                let _ = stream.set_nodelay(true);
                let service = service.clone();
                let metrics = metrics.clone();
                let stop = for_connections.clone();
                connections.spawn(async move {
                    let _permit = permit;
                    // Reports the end however the task ends: returned, panicked, or aborted at
                    // the end of the grace period (then `Shutdown`).
                    let mut open = Open::new(metrics.clone());
                    let why = connection(stream, service, protocols, timeouts, &metrics, on_panic, stop).await;
                    open.why = why;
                });
            }
            Some(_) = connections.join_next(), if !connections.is_empty() => {}
            _ = async { let _ = stop.wait_for(|s| *s).await; } => break,
        }
    }
    drop(listener);
    // Every connection saw `stop` and is finishing; the rest are closed after the grace period.
    let drained = tokio::time::timeout(timeouts.grace, async {
        while connections.join_next().await.is_some() {}
    })
    .await;
    if drained.is_err() {
        tracing::warn!(
            port,
            "connections still open after the grace period of {:?}: closed",
            timeouts.grace
        );
        connections.abort_all();
        while connections.join_next().await.is_some() {}
    }
    Ok(())
}

/// An open connection in the metrics; its end is reported when dropped.
struct Open {
    metrics: Arc<Metrics>,
    why: Closed,
}

impl Open {
    fn new(metrics: Arc<Metrics>) -> Open {
        metrics.connection_opened();
        Open {
            metrics,
            why: Closed::Shutdown,
        }
    }
}

impl Drop for Open {
    fn drop(&mut self) {
        self.metrics.connection_closed(self.why);
    }
}

/// Why a connection ended (metrics).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Closed {
    /// The client closed it, or it ended after a request.
    Normal,
    /// No (complete) request head in time.
    HeaderTimeout,
    /// No request in flight for the idle timeout.
    Idle,
    /// Still open at the end of the shutdown grace period.
    Shutdown,
    /// A protocol error or a keep-alive PING not answered.
    Error,
}

impl Closed {
    /// The label in `/metrics`.
    pub fn name(self) -> &'static str {
        match self {
            Closed::Normal => "normal",
            Closed::HeaderTimeout => "header_timeout",
            Closed::Idle => "idle",
            Closed::Shutdown => "shutdown",
            Closed::Error => "error",
        }
    }
}

async fn connection<S, B>(
    stream: TcpStream,
    service: S,
    protocols: Protocols,
    timeouts: Timeouts,
    metrics: &Arc<Metrics>,
    on_panic: PanicResponse<B>,
    mut stop: watch::Receiver<bool>,
) -> Closed
where
    S: tower::Service<Request<IdleBody>, Response = Response<B>, Error = Infallible>
        + Clone
        + Send
        + 'static,
    S::Future: Send + 'static,
    B: Body<Data = Bytes> + Send + Unpin + 'static,
    B::Error: Into<Box<dyn std::error::Error + Send + Sync>>,
{
    let track = Arc::new(Track::new(protocols));
    let io = TokioIo::new(Watched {
        inner: stream,
        track: track.clone(),
    });
    let svc = {
        let track = track.clone();
        let metrics = metrics.clone();
        hyper::service::service_fn(move |req: Request<Incoming>| {
            let busy = Busy::begin(&track, &metrics);
            let id = request_id_of(&req);
            // A body must arrive within the body timeout as a whole, except a stream of upload
            // batches, whose messages are bounded one by one (`grpc.rs`).
            let whole = req.uri().path() != STREAMING_UPLOAD;
            let req = req.map(|b| IdleBody::new(b, timeouts.body, whole));
            let fut = service.clone().oneshot(req);
            let metrics = metrics.clone();
            REQUEST_ID.scope(id.clone(), async move {
                let r = std::panic::AssertUnwindSafe(fut).catch_unwind().await;
                let mut response = match r {
                    Ok(Ok(r)) => r,
                    Ok(Err(never)) => match never {},
                    Err(panic) => {
                        let what = panic
                            .downcast_ref::<&str>()
                            .map(|s| s.to_string())
                            .or_else(|| panic.downcast_ref::<String>().cloned())
                            .unwrap_or_else(|| "a panic".into());
                        metrics.panicked();
                        tracing::error!(request_id = %id, "handler panicked: {what}");
                        on_panic(&id)
                    }
                };
                if let Ok(v) = HeaderValue::from_str(&id) {
                    response.headers_mut().insert("x-request-id", v);
                }
                // In flight until its body has been sent (or dropped).
                Ok::<_, Infallible>(response.map(|b| Tracked {
                    inner: b,
                    busy: Some(busy),
                }))
            })
        })
    };
    let mut builder = hyper_util::server::conn::auto::Builder::new(TokioExecutor::new());
    builder
        .http1()
        .keep_alive(true)
        .timer(TokioTimer::new())
        // Our own header deadline (below) covers this; hyper's would also close idle
        // keep-alive connections after the header time.
        .header_read_timeout(None);
    builder
        .http2()
        .timer(TokioTimer::new())
        .keep_alive_interval(Some(timeouts.keepalive_interval))
        .keep_alive_timeout(timeouts.keepalive);
    if protocols == Protocols::Http2 {
        builder = builder.http2_only();
    }
    let conn = builder.serve_connection(io, svc);
    tokio::pin!(conn);
    let mut closing: Option<(Instant, Closed)> = None;
    let mut stopping = { *stop.borrow() };
    if stopping {
        conn.as_mut().graceful_shutdown();
    }
    loop {
        let now = Instant::now();
        let wake = match closing {
            // Asked to finish: closed for good a little later unless a request is in flight.
            Some((at, _)) => at,
            // Stopping: asked again now and then (a REST connection that turns out to be
            // HTTP/2 after the first ask starts a new HTTP/2 state that was never asked).
            None if stopping => now + Duration::from_millis(100),
            None => track.deadline(&timeouts).unwrap_or(now + timeouts.idle),
        };
        tokio::select! {
            r = conn.as_mut() => {
                return match (closing, r) {
                    (Some((_, why)), _) => why,
                    (None, Ok(())) => Closed::Normal,
                    (None, Err(e)) => {
                        tracing::debug!("connection error: {e}");
                        Closed::Error
                    }
                };
            }
            _ = track.changed.notified() => {}
            _ = async { let _ = stop.wait_for(|s| *s).await; }, if !stopping => {
                stopping = true;
                conn.as_mut().graceful_shutdown();
            }
            _ = tokio::time::sleep_until(wake) => {
                if let Some((_, why)) = closing {
                    // (A request that arrived after the GOAWAY is answered first; it is
                    // bounded by the body timeout and its deadline.)
                    if track.in_flight() == 0 {
                        return why;
                    }
                    closing = Some((Instant::now() + Duration::from_secs(1), why));
                    continue;
                }
                if stopping {
                    conn.as_mut().graceful_shutdown();
                    continue;
                }
                if let Some(why) = track.expired(Instant::now(), &timeouts) {
                    conn.as_mut().graceful_shutdown();
                    closing = Some((Instant::now() + Duration::from_secs(1), why));
                }
            }
        }
    }
}

/// What the timeouts look at: requests in flight, since when the connection is idle, since when
/// a request head is arriving.
struct Track {
    inner: Mutex<TrackInner>,
    changed: Notify,
}

struct TrackInner {
    in_flight: usize,
    /// Start of the current idle stretch (or the connection's open).
    idle_since: Instant,
    /// When a head began arriving (the open, for the first request).
    head_since: Option<Instant>,
    protocol: Seen,
    prefix: Vec<u8>,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Seen {
    Unknown,
    Http1,
    Http2,
}

const H2_PREFACE: &[u8] = b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n";

impl Track {
    fn new(protocols: Protocols) -> Track {
        let now = Instant::now();
        Track {
            inner: Mutex::new(TrackInner {
                in_flight: 0,
                idle_since: now,
                head_since: Some(now),
                protocol: if protocols == Protocols::Http2 {
                    Seen::Http2
                } else {
                    Seen::Unknown
                },
                prefix: Vec::new(),
            }),
            changed: Notify::new(),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, TrackInner> {
        self.inner
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    /// Bytes arrived.
    fn read(&self, bytes: &[u8]) {
        let mut t = self.lock();
        if t.protocol == Seen::Unknown {
            let take = (H2_PREFACE.len() - t.prefix.len()).min(bytes.len());
            t.prefix.extend_from_slice(&bytes[..take]);
            if !H2_PREFACE.starts_with(&t.prefix) {
                t.protocol = Seen::Http1;
            } else if t.prefix.len() == H2_PREFACE.len() {
                t.protocol = Seen::Http2;
            }
        }
        // An HTTP/1.1 head begins with the first byte after an idle stretch. (HTTP/2 frames
        // arrive while idle too — pings, window updates —, so there only the first request's
        // deadline and the idle timeout apply.)
        if t.protocol == Seen::Http1 && t.in_flight == 0 && t.head_since.is_none() {
            t.head_since = Some(Instant::now());
            drop(t);
            self.changed.notify_one();
        }
    }

    /// Requests in flight (their answers not yet sent).
    fn in_flight(&self) -> usize {
        self.lock().in_flight
    }

    /// When the next timeout would expire, if none is in flight.
    fn deadline(&self, timeouts: &Timeouts) -> Option<Instant> {
        let t = self.lock();
        if t.in_flight > 0 {
            return None;
        }
        let idle = t.idle_since + timeouts.idle;
        Some(match t.head_since {
            Some(h) => idle.min(h + timeouts.header),
            None => idle,
        })
    }

    /// Which timeout has expired, if any.
    fn expired(&self, now: Instant, timeouts: &Timeouts) -> Option<Closed> {
        let t = self.lock();
        if t.in_flight > 0 {
            return None;
        }
        if t.head_since.is_some_and(|h| now >= h + timeouts.header) {
            return Some(Closed::HeaderTimeout);
        }
        (now >= t.idle_since + timeouts.idle).then_some(Closed::Idle)
    }
}

/// A request in flight on a connection (ends when dropped, panics included).
struct Busy(Arc<Track>, Arc<Metrics>);

impl Busy {
    fn begin(track: &Arc<Track>, metrics: &Arc<Metrics>) -> Busy {
        {
            let mut t = track.lock();
            t.in_flight += 1;
            t.head_since = None;
        }
        metrics.request_started();
        track.changed.notify_one();
        Busy(track.clone(), metrics.clone())
    }
}

impl Drop for Busy {
    fn drop(&mut self) {
        self.1.request_finished();
        {
            let mut t = self.0.lock();
            t.in_flight -= 1;
            if t.in_flight == 0 {
                t.idle_since = Instant::now();
            }
        }
        self.0.changed.notify_one();
    }
}

/// The socket, telling [`Track`] what arrives.
struct Watched {
    inner: TcpStream,
    track: Arc<Track>,
}

impl AsyncRead for Watched {
    fn poll_read(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<io::Result<()>> {
        let before = buf.filled().len();
        let r = Pin::new(&mut self.inner).poll_read(cx, buf);
        if let Poll::Ready(Ok(())) = r
            && buf.filled().len() > before
        {
            self.track.read(&buf.filled()[before..]);
        }
        r
    }
}

impl AsyncWrite for Watched {
    fn poll_write(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<io::Result<usize>> {
        Pin::new(&mut self.inner).poll_write(cx, buf)
    }

    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_flush(cx)
    }

    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_shutdown(cx)
    }

    fn poll_write_vectored(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[io::IoSlice<'_>],
    ) -> Poll<io::Result<usize>> {
        Pin::new(&mut self.inner).poll_write_vectored(cx, bufs)
    }

    fn is_write_vectored(&self) -> bool {
        self.inner.is_write_vectored()
    }
}

/// The gRPC method whose request is a stream of batches (bounded per message instead).
pub const STREAMING_UPLOAD: &str = "/aad.v1.Planner/UploadActionDataStream";

/// A request body that fails when it does not arrive in time: no frame for the body timeout, or
/// (`whole`) not complete within it. Its error is a `DEADLINE_EXCEEDED` status, which tonic
/// answers as such and `http::JsonRequest` as 408.
pub struct IdleBody {
    inner: Incoming,
    limit: Duration,
    stall: Option<Pin<Box<tokio::time::Sleep>>>,
    whole: Option<Pin<Box<tokio::time::Sleep>>>,
    want_whole: bool,
}

impl IdleBody {
    fn new(inner: Incoming, limit: Duration, whole: bool) -> IdleBody {
        IdleBody {
            inner,
            limit,
            stall: None,
            whole: None,
            want_whole: whole,
        }
    }
}

/// Whether an error (or one of its sources) is a body that did not arrive in time.
pub fn is_body_timeout(e: &(dyn std::error::Error + 'static)) -> bool {
    std::iter::successors(Some(e), |e| e.source()).any(|e| {
        e.downcast_ref::<tonic::Status>()
            .is_some_and(|s| s.code() == tonic::Code::DeadlineExceeded)
    })
}

impl Body for IdleBody {
    type Data = Bytes;
    type Error = Box<dyn std::error::Error + Send + Sync>;

    fn poll_frame(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
    ) -> Poll<Option<Result<Frame<Bytes>, Self::Error>>> {
        let this = &mut *self;
        let limit = this.limit;
        if this.want_whole && this.whole.is_none() {
            this.whole = Some(Box::pin(tokio::time::sleep(limit)));
        }
        match Pin::new(&mut this.inner).poll_frame(cx) {
            Poll::Ready(r) => {
                this.stall = None;
                Poll::Ready(r.map(|f| f.map_err(Into::into)))
            }
            Poll::Pending => {
                let stall = this
                    .stall
                    .get_or_insert_with(|| Box::pin(tokio::time::sleep(limit)));
                let late = stall.as_mut().poll(cx).is_ready()
                    || this
                        .whole
                        .as_mut()
                        .is_some_and(|w| w.as_mut().poll(cx).is_ready());
                if late {
                    let s = tonic::Status::deadline_exceeded(format!(
                        "the request body did not arrive within {limit:?}"
                    ));
                    Poll::Ready(Some(Err(Box::new(s))))
                } else {
                    Poll::Pending
                }
            }
        }
    }

    fn is_end_stream(&self) -> bool {
        self.inner.is_end_stream()
    }

    fn size_hint(&self) -> SizeHint {
        self.inner.size_hint()
    }
}

/// A response body that keeps its request in flight (for the idle timeout) until it has been
/// sent or dropped.
pub struct Tracked<B> {
    inner: B,
    busy: Option<Busy>,
}

impl<B: Body + Unpin> Body for Tracked<B> {
    type Data = B::Data;
    type Error = B::Error;

    fn poll_frame(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
    ) -> Poll<Option<Result<Frame<B::Data>, B::Error>>> {
        let r = Pin::new(&mut self.inner).poll_frame(cx);
        if matches!(r, Poll::Ready(None) | Poll::Ready(Some(Err(_)))) {
            self.busy = None;
        }
        r
    }

    fn is_end_stream(&self) -> bool {
        self.inner.is_end_stream()
    }

    fn size_hint(&self) -> SizeHint {
        self.inner.size_hint()
    }
}
