//! Co-Simulation timing driver of pack/bench: dlopens an FMU's binary and
//! runs one fmi2DoStep loop through the C API, timing only the loop.
//!
//! It knows no model: the caller (pack/capi.py) reads the FMU's own
//! modelDescription.xml and passes the GUID and value references, so the
//! same driver runs USMContact, USMStator and USMDrive, and binaries built
//! from other revisions whose value references differ (`pack/bench
//! --against REV`).
//!
//! Build:  cargo build --release --example cs_driver
//! Usage:  target/release/examples/cs_driver --lib DIR/binaries/linux64/USMContact.so \
//!             --guid GUID [--real VR=X]... [--integer VR=N]... [--boolean VR=0|1]...
//!             [--feed IN,C,G1,OUT1[,G2,OUT2]...]... [--read VR[,VR]...]
//!             [--repeats N] [--stop 1.0] [--step 1e-3] [--tol RTOL]
//!
//! The values are set after fmi2Instantiate, before fmi2SetupExperiment.
//! `--feed` closes a linear loop around the FMU, the stand-in for a coupled
//! partner: before every step, input IN = C + G1·OUT1 + G2·OUT2 + … from the
//! outputs of the previous step (one fmi2GetReal and one fmi2SetReal per
//! step for all feeds). Output: a CSV header and one line,
//! `stop_time,step,repeats,median_s,min_s,max_s,rtf_median,vr<VR>...`, the
//! last columns the `--read` values at the end of the last run (rtf =
//! simulated seconds per wall second, from the median wall time).
//!
//! The timed loop is the function `timed_loop` (never inlined), so that
//! `valgrind --tool=callgrind --toggle-collect='*timed_loop*'` counts the
//! instructions of the loop alone.
use std::ffi::{c_void, CString};
use std::time::Instant;

use fmi_sys::fmi2::*;
use libloading::Library;

#[path = "../tests/common/fmi_api.rs"]
mod fmi_api;
use fmi_api::Api;

/// The FMU's messages (fmi-sys's logger callback hands them to the `log`
/// crate) on stderr, so that a refused call says why.
struct StderrLog;

impl log::Log for StderrLog {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        eprintln!("{}: {}", record.level(), record.args());
    }
    fn flush(&self) {}
}

/// Loads the FMU binary at `path` (kept alive for the whole run).
fn load(path: &str) -> (Library, Api) {
    // SAFETY: the FMU binary is a plain shared library without constructors
    // beyond Rust's std, and exports the FMI 2.0 functions.
    let lib = unsafe { Library::new(path) }.unwrap_or_else(|e| panic!("cannot load {path}: {e}"));
    let api = unsafe { Api::load(&lib) };
    (lib, api)
}

/// `VR=VALUE` of `--real`, `--integer`, `--boolean`.
fn assignment<T: std::str::FromStr>(s: &str) -> Result<(u32, T), String> {
    let (vr, value) = s.split_once('=').ok_or(format!("{s}: expected VR=VALUE"))?;
    let vr = vr
        .parse()
        .map_err(|_| format!("{s}: bad value reference"))?;
    let value = value.parse().map_err(|_| format!("{s}: bad value"))?;
    Ok((vr, value))
}

/// One `--feed`: input `target` = `offset` + Σ gain · output.
#[derive(Clone, Debug)]
struct Feed {
    target: u32,
    offset: f64,
    terms: Vec<(f64, u32)>,
}

fn feed(s: &str) -> Result<Feed, String> {
    let f: Vec<&str> = s.split(',').collect();
    if f.len() < 2 || !f.len().is_multiple_of(2) {
        return Err(format!("{s}: expected IN,C[,G,OUT]..."));
    }
    let num = |x: &str| x.parse::<f64>().map_err(|_| format!("{s}: bad number {x}"));
    let vr = |x: &str| {
        x.parse::<u32>()
            .map_err(|_| format!("{s}: bad value reference {x}"))
    };
    let mut terms = Vec::new();
    for pair in f[2..].chunks(2) {
        terms.push((num(pair[0])?, vr(pair[1])?));
    }
    Ok(Feed {
        target: vr(f[0])?,
        offset: num(f[1])?,
        terms,
    })
}

/// Co-Simulation timing driver (see the module doc).
#[derive(clap::Parser)]
struct Args {
    /// The FMU's binary (binaries/<platform>/<model>.so of an extracted FMU).
    #[arg(long)]
    lib: String,
    /// The GUID of the FMU's modelDescription.xml.
    #[arg(long)]
    guid: String,
    /// A Real to set before the experiment, VR=X.
    #[arg(long, value_parser = assignment::<f64>)]
    real: Vec<(u32, f64)>,
    /// An Integer to set before the experiment, VR=N.
    #[arg(long, value_parser = assignment::<i32>)]
    integer: Vec<(u32, i32)>,
    /// A Boolean to set before the experiment, VR=0 or VR=1.
    #[arg(long, value_parser = assignment::<i32>)]
    boolean: Vec<(u32, i32)>,
    /// A linear feedback before every step, IN,C,G1,OUT1,...: IN = C + G1 OUT1 + ...
    #[arg(long, value_parser = feed)]
    feed: Vec<Feed>,
    /// Reals read at the end of the last run (comma-separated value references).
    #[arg(long, value_delimiter = ',')]
    read: Vec<u32>,
    /// Timed runs (the median is reported).
    #[arg(long, default_value_t = 5)]
    repeats: usize,
    /// Simulated seconds per run.
    #[arg(long, default_value_t = 1.0)]
    stop: f64,
    /// Communication step, s.
    #[arg(long, default_value_t = 1e-3)]
    step: f64,
    /// Tolerance for fmi2SetupExperiment (none: the FMU's default).
    #[arg(long)]
    tol: Option<f64>,
}

fn ok(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2Status_fmi2OK, "{what} returned status {status}");
}

/// The feeds' buffers, allocated once: the outputs read (one fmi2GetReal),
/// the inputs set (one fmi2SetReal).
struct Loop {
    feeds: Vec<Feed>,
    sources: Vec<u32>,
    source_values: Vec<f64>,
    targets: Vec<u32>,
    target_values: Vec<f64>,
}

impl Loop {
    fn new(feeds: &[Feed]) -> Loop {
        let mut sources: Vec<u32> = feeds
            .iter()
            .flat_map(|f| f.terms.iter().map(|t| t.1))
            .collect();
        sources.sort_unstable();
        sources.dedup();
        Loop {
            feeds: feeds.to_vec(),
            source_values: vec![0.0; sources.len()],
            sources,
            targets: feeds.iter().map(|f| f.target).collect(),
            target_values: vec![0.0; feeds.len()],
        }
    }

    /// Reads the outputs, sets the inputs of every feed.
    unsafe fn close(&mut self, api: &Api, c: fmi2Component) {
        if self.feeds.is_empty() {
            return;
        }
        let (src, vals) = (&self.sources, &mut self.source_values);
        ok(
            (api.fmi2GetReal)(c, src.as_ptr(), src.len(), vals.as_mut_ptr()),
            "fmi2GetReal(feed outputs)",
        );
        for (f, out) in self.feeds.iter().zip(self.target_values.iter_mut()) {
            *out = f.offset;
            for &(gain, vr) in &f.terms {
                let k = self.sources.binary_search(&vr).unwrap_or_default();
                *out += gain * self.source_values[k];
            }
        }
        let (tgt, vals) = (&self.targets, &self.target_values);
        ok(
            (api.fmi2SetReal)(c, tgt.as_ptr(), tgt.len(), vals.as_ptr()),
            "fmi2SetReal(feed inputs)",
        );
    }
}

/// The timed part: `n` steps of `step` from t = 0, the feeds closed before
/// each. Returns the wall seconds.
#[inline(never)]
fn timed_loop(api: &Api, c: fmi2Component, n: u64, step: f64, feeds: &mut Loop) -> f64 {
    let t_start = Instant::now();
    for i in 0..n {
        let t = i as f64 * step;
        // SAFETY: `c` is a live instance of the library `api` was loaded from.
        let s = unsafe {
            feeds.close(api, c);
            (api.fmi2DoStep)(c, t, step, 1)
        };
        if s != fmi2Status_fmi2OK {
            panic!("fmi2DoStep at t = {t} returned {s}");
        }
    }
    t_start.elapsed().as_secs_f64()
}

/// Instantiates, sets the values, initialises.
unsafe fn started(api: &Api, a: &Args) -> fmi2Component {
    let name = CString::new("bench").unwrap();
    let guid = CString::new(a.guid.as_str()).unwrap();
    let callbacks = fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut::<c_void>(),
    };
    let c = (api.fmi2Instantiate)(
        name.as_ptr(),
        fmi2Type_fmi2CoSimulation,
        guid.as_ptr(),
        std::ptr::null(),
        &callbacks,
        0,
        0,
    );
    assert!(
        !c.is_null(),
        "fmi2Instantiate returned NULL (GUID mismatch?)"
    );
    for &(vr, x) in &a.integer {
        ok((api.fmi2SetInteger)(c, &vr, 1, &x), "fmi2SetInteger");
    }
    for &(vr, x) in &a.boolean {
        ok((api.fmi2SetBoolean)(c, &vr, 1, &x), "fmi2SetBoolean");
    }
    for &(vr, x) in &a.real {
        ok((api.fmi2SetReal)(c, &vr, 1, &x), "fmi2SetReal");
    }
    // --tol: the tolerance an importer gives (pack/bench passes the
    // DefaultExperiment's, as fmpy does); none: the FMU's own default.
    let (tol_defined, tol_value) = a.tol.map_or((0, 0.0), |t| (1, t));
    ok(
        (api.fmi2SetupExperiment)(c, tol_defined, tol_value, 0.0, 1, a.stop),
        "fmi2SetupExperiment",
    );
    ok(
        (api.fmi2EnterInitializationMode)(c),
        "fmi2EnterInitializationMode",
    );
    ok(
        (api.fmi2ExitInitializationMode)(c),
        "fmi2ExitInitializationMode",
    );
    c
}

/// One run: the wall seconds of the loop and the `--read` values at its end.
fn run(api: &Api, a: &Args) -> (f64, Vec<f64>) {
    let mut feeds = Loop::new(&a.feed);
    let n = (a.stop / a.step).round() as u64;
    // SAFETY: the functions of one loaded FMI 2.0 library, called in the
    // standard's order on the instance they created.
    unsafe {
        let c = started(api, a);
        let wall = timed_loop(api, c, n, a.step, &mut feeds);
        let mut out = vec![0.0; a.read.len()];
        ok(
            (api.fmi2GetReal)(c, a.read.as_ptr(), a.read.len(), out.as_mut_ptr()),
            "fmi2GetReal",
        );
        (api.fmi2Terminate)(c);
        (api.fmi2FreeInstance)(c);
        (wall, out)
    }
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn main() {
    let a = <Args as clap::Parser>::parse();
    let _ = log::set_logger(&StderrLog).map(|()| log::set_max_level(log::LevelFilter::Warn));
    let (_lib, api) = load(&a.lib);
    let mut walls = Vec::with_capacity(a.repeats);
    let mut last = Vec::new();
    for _ in 0..a.repeats.max(1) {
        let (w, read) = run(&api, &a);
        walls.push(w);
        last = read;
    }
    let min = walls.iter().cloned().fold(f64::INFINITY, f64::min);
    let max = walls.iter().cloned().fold(0.0, f64::max);
    let med = median(&mut walls);
    let names: Vec<String> = a.read.iter().map(|vr| format!(",vr{vr}")).collect();
    println!(
        "stop_time,step,repeats,median_s,min_s,max_s,rtf_median{}",
        names.concat()
    );
    let values: Vec<String> = last.iter().map(|x| format!(",{x:e}")).collect();
    println!(
        "{},{},{},{:.6e},{:.6e},{:.6e},{:.6e}{}",
        a.stop,
        a.step,
        walls.len(),
        med,
        min,
        max,
        a.stop / med,
        values.concat()
    );
}
