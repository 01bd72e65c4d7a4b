//! Development aid: runs many validity checks of free configurations in the benchmark scene, for
//! instruction counting under `valgrind --tool=callgrind` (stable where wall time is noisy).
#[path = "../benches/common/mod.rs"]
mod common;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(20_000);
    let (_robot, world, _all, free) = common::setup();
    let mut s = world.scratch();
    let t = std::time::Instant::now();
    let mut ok = 0;
    for i in 0..n {
        ok += world.is_valid_unchecked(&free[i % free.len()], &mut s) as usize;
    }
    println!(
        "{ok}/{n} free, {:.0} ns per check",
        t.elapsed().as_nanos() as f64 / n as f64
    );
}
