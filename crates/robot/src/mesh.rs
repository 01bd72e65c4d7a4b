//! Mesh collision geometry: a URDF `<mesh filename scale>` (STL, COLLADA `.dae`, OBJ — read by
//! the `mesh-loader` crate) becomes convex parts the checker can test, and the parts are cached
//! by the file's content.
//!
//! - **Where the file is.** `package://NAME/rest` is looked up in a [`PackagePath`] (the roots of
//!   ROS's `ROS_PACKAGE_PATH` convention: each root is a package or holds packages, found by the
//!   `<name>` of their `package.xml` or, without one, by their folder name); `file:///abs` and
//!   absolute paths are used as they are; a relative path is relative to the URDF's folder. The
//!   caller supplies the roots (this crate reads no environment variable).
//! - **One hull or several.** Each mesh becomes its convex hull (scale applied). When the hull is
//!   far from the mesh — its volume more than [`MeshOptions::decompose_ratio`] times the volume
//!   the closed mesh encloses — the mesh is decomposed with parry's VHACD into several hulls
//!   (exact hulls of the mesh's own triangles per part); the decomposition is kept only if every
//!   mesh vertex, edge midpoint and triangle centroid lies inside one of its hulls (else the single
//!   hull, which always encloses the mesh). An open mesh (no enclosed volume) keeps its single hull. Collision checks stay
//!   conservative either way: the parts cover the mesh.
//! - **The cache.** Decoding a large COLLADA file and computing hulls takes a while; with
//!   [`MeshOptions::cache_dir`] the parts are written there once, under a key made of the file's
//!   bytes, the scale and the options (FNV-1a 64 of them, and the format version), and read back
//!   on the next start. A cache file that does not decode is recomputed and replaced.
//!
//! **Architecture Invariant:** besides the asset files it is pointed at, this module writes only
//! to the cache directory its caller names.

use std::path::{Path, PathBuf};

use crate::error::{Result, RobotError};

/// Roots in which `package://` URIs are looked up.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct PackagePath {
    roots: Vec<PathBuf>,
}

impl PackagePath {
    /// The given roots, searched in order.
    pub fn new(roots: Vec<PathBuf>) -> PackagePath {
        PackagePath { roots }
    }

    /// Roots from a `ROS_PACKAGE_PATH`-style list (`:`-separated; empty entries skipped).
    pub fn parse(list: &str) -> PackagePath {
        PackagePath::new(
            list.split(':')
                .filter(|s| !s.is_empty())
                .map(PathBuf::from)
                .collect(),
        )
    }

    /// The roots.
    pub fn roots(&self) -> &[PathBuf] {
        &self.roots
    }

    /// The folder of package `name`: a root that is that package, or a folder below a root (at
    /// most four levels down) whose `package.xml` names it — or, without a `package.xml`, whose
    /// folder name it is.
    pub fn find_package(&self, name: &str) -> Option<PathBuf> {
        fn search(dir: &Path, name: &str, depth: usize) -> Option<PathBuf> {
            let manifest = dir.join("package.xml");
            let named = match std::fs::read_to_string(&manifest) {
                Ok(text) => package_name(&text).is_some_and(|n| n == name),
                Err(_) => dir.file_name().is_some_and(|f| f == name),
            };
            if named {
                return Some(dir.to_path_buf());
            }
            if depth == 0 {
                return None;
            }
            let mut subdirs: Vec<PathBuf> = std::fs::read_dir(dir)
                .ok()?
                .filter_map(|e| e.ok())
                .map(|e| e.path())
                .filter(|p| p.is_dir())
                .collect();
            subdirs.sort();
            subdirs.iter().find_map(|d| search(d, name, depth - 1))
        }
        self.roots.iter().find_map(|r| search(r, name, 4))
    }

    /// The file a URDF `filename` names (see the module doc); `urdf_dir` is the URDF's folder.
    pub fn resolve(&self, filename: &str, urdf_dir: &Path) -> Result<PathBuf> {
        if let Some(rest) = filename.strip_prefix("package://") {
            let (package, path) = rest.split_once('/').unwrap_or((rest, ""));
            let dir = self.find_package(package).ok_or_else(|| RobotError::Mesh {
                file: filename.to_string(),
                message: format!(
                    "package `{package}` not found in the package path {:?} (set it with \
                     --package-path or ROS_PACKAGE_PATH)",
                    self.roots
                ),
            })?;
            return Ok(dir.join(path));
        }
        if let Some(abs) = filename.strip_prefix("file://") {
            return Ok(PathBuf::from(abs));
        }
        let p = Path::new(filename);
        Ok(if p.is_absolute() {
            p.to_path_buf()
        } else {
            urdf_dir.join(p)
        })
    }
}

/// The `<name>` of a `package.xml`.
fn package_name(text: &str) -> Option<&str> {
    let start = text.find("<name>")? + "<name>".len();
    let end = text[start..].find("</name>")? + start;
    Some(text[start..end].trim())
}

/// How meshes become collision geometry.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshOptions {
    /// Where `package://` URIs are looked up.
    pub package_path: PackagePath,
    /// Where computed parts are cached (none: computed at every load).
    pub cache_dir: Option<PathBuf>,
    /// A closed mesh whose hull is larger than this many times its volume is decomposed.
    pub decompose_ratio: f64,
    /// Most parts of a decomposition.
    pub max_parts: u32,
}

impl Default for MeshOptions {
    fn default() -> Self {
        MeshOptions {
            package_path: PackagePath::default(),
            cache_dir: None,
            decompose_ratio: 1.5,
            max_parts: 16,
        }
    }
}

/// One convex part of a mesh, in the mesh's frame (scale applied).
#[derive(Clone, Debug, PartialEq)]
pub struct ConvexPart {
    /// The hull's vertices.
    pub points: Vec<[f64; 3]>,
    /// Its triangles (indices into `points`, counter-clockwise seen from outside).
    pub triangles: Vec<[u32; 3]>,
}

impl ConvexPart {
    /// The centre of the part's vertices' bounding box.
    pub fn centre(&self) -> [f64; 3] {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in &self.points {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        [
            0.5 * (lo[0] + hi[0]),
            0.5 * (lo[1] + hi[1]),
            0.5 * (lo[2] + hi[2]),
        ]
    }

    /// The radius of the smallest sphere about `centre` that holds every vertex.
    pub fn radius_about(&self, centre: [f64; 3]) -> f64 {
        self.points
            .iter()
            .map(|p| {
                ((p[0] - centre[0]).powi(2)
                    + (p[1] - centre[1]).powi(2)
                    + (p[2] - centre[2]).powi(2))
                .sqrt()
            })
            .fold(0.0, f64::max)
    }

    /// The volume it encloses.
    pub fn volume(&self) -> f64 {
        enclosed_volume(&self.points, &self.triangles)
    }
}

/// What loading one mesh gave.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshGeometry {
    /// The file read.
    pub path: PathBuf,
    /// The convex parts (one: the hull).
    pub parts: Vec<ConvexPart>,
    /// Vertices of the mesh (scaled), for reports.
    pub vertex_count: usize,
    /// The volume the mesh encloses (0 for an open mesh).
    pub mesh_volume: f64,
    /// The volume of its single hull.
    pub hull_volume: f64,
    /// Whether the parts came from the cache.
    pub cached: bool,
}

/// Loads the mesh at `path` (STL, DAE or OBJ by extension), scales it, and makes its convex parts
/// (see the module doc), from the cache when it has them.
pub fn load_mesh(path: &Path, scale: [f64; 3], opts: &MeshOptions) -> Result<MeshGeometry> {
    let err = |message: String| RobotError::Mesh {
        file: path.display().to_string(),
        message,
    };
    for (k, s) in scale.iter().enumerate() {
        if !(s.is_finite() && *s != 0.0) {
            return Err(err(format!(
                "scale[{k}] must be finite and non-zero, got {s}"
            )));
        }
    }
    let bytes = std::fs::read(path).map_err(|e| err(format!("cannot read: {e}")))?;
    let key = cache_key(&bytes, scale, opts);
    let cache_file = opts
        .cache_dir
        .as_ref()
        .map(|d| d.join(format!("{key:016x}.hull")));
    // A cached result spares decoding the file too.
    if let Some(f) = &cache_file
        && let Ok(blob) = std::fs::read(f)
        && let Some((parts, stats)) = decode_parts(&blob)
    {
        return Ok(MeshGeometry {
            path: path.to_path_buf(),
            parts,
            vertex_count: stats.vertex_count,
            mesh_volume: stats.mesh_volume,
            hull_volume: stats.hull_volume,
            cached: true,
        });
    }
    let (points, triangles) = decode(path, &bytes, scale).map_err(err)?;
    if points.len() < 4 {
        return Err(err(format!(
            "a mesh needs at least 4 vertices, got {}",
            points.len()
        )));
    }
    let mesh_volume = enclosed_volume(&points, &triangles).max(0.0);
    let hull = crate::math::convex_hull(&points).ok_or_else(|| {
        err("the mesh is degenerate (its vertices span no volume): no convex hull".into())
    })?;
    let hull_volume = hull.volume();
    let mut parts = vec![hull];
    // (A mesh whose triangles are not consistently oriented gives a negative or tiny volume:
    // treated as open.)
    if mesh_volume > 1e-12 && hull_volume > opts.decompose_ratio * mesh_volume {
        let pieces = crate::math::convex_decomposition(&points, &triangles, opts.max_parts);
        // The parts must hold the whole surface, not only its vertices: the vertices, every
        // edge's midpoint and every triangle's centroid.
        let mut surface = points.clone();
        for t in &triangles {
            let [a, b, c] = t.map(|i| points[i as usize]);
            let mid = |p: [f64; 3], q: [f64; 3]| {
                [
                    0.5 * (p[0] + q[0]),
                    0.5 * (p[1] + q[1]),
                    0.5 * (p[2] + q[2]),
                ]
            };
            surface.extend([mid(a, b), mid(b, c), mid(c, a)]);
            surface.push([
                (a[0] + b[0] + c[0]) / 3.0,
                (a[1] + b[1] + c[1]) / 3.0,
                (a[2] + b[2] + c[2]) / 3.0,
            ]);
        }
        if pieces.len() > 1 && covers(&pieces, &surface) {
            parts = pieces;
        }
    }
    if let Some(f) = &cache_file {
        // Best effort: a cache that cannot be written costs the next start some time, nothing
        // else. Written to a temporary file first, so a reader never sees half of it.
        if let Some(dir) = f.parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        let tmp = temporary_beside(f);
        let stats = Stats {
            vertex_count: points.len(),
            mesh_volume,
            hull_volume,
        };
        if std::fs::write(&tmp, encode_parts(&parts, &stats)).is_ok() {
            let _ = std::fs::rename(&tmp, f);
        }
    }
    Ok(MeshGeometry {
        path: path.to_path_buf(),
        parts,
        vertex_count: points.len(),
        mesh_volume,
        hull_volume,
        cached: false,
    })
}

/// Vertices and triangles.
/// A mesh's vertices and triangles (indices into the vertices).
type TriangleMesh = (Vec<[f64; 3]>, Vec<[u32; 3]>);

/// Triangles (each its three corners) as a parry triangle mesh, `None` when there are none.
pub fn parry_trimesh(triangles: &[[[f64; 3]; 3]]) -> Option<parry3d::shape::TriMesh> {
    let points: Vec<parry3d::math::Point<f32>> = triangles
        .iter()
        .flatten()
        .map(|p| parry3d::math::Point::new(p[0] as f32, p[1] as f32, p[2] as f32))
        .collect();
    let indices: Vec<[u32; 3]> = (0..triangles.len() as u32)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect();
    parry3d::shape::TriMesh::new(points, indices).ok()
}

/// The triangles of a mesh file (STL, COLLADA or OBJ), every sub-mesh merged, in the file's
/// frame scaled by `scale`, as they are: not decomposed, not cached (see
/// [`crate::RobotModel::mesh_triangles`]).
pub(crate) fn load_triangles(path: &Path, scale: [f64; 3]) -> Result<TriangleMesh> {
    let err = |message: String| RobotError::Mesh {
        file: path.display().to_string(),
        message,
    };
    let bytes = std::fs::read(path).map_err(|e| err(format!("cannot read: {e}")))?;
    decode(path, &bytes, scale).map_err(err)
}

/// A temporary file name beside `f`, unique to this process and call (threads of one process
/// may write the same cache entry at once; each renames its own complete file into place).
pub fn temporary_beside(f: &Path) -> PathBuf {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    f.with_extension(format!("tmp{}-{n}", std::process::id()))
}

/// The mesh's vertices (scaled) and triangles, every sub-mesh merged.
fn decode(path: &Path, bytes: &[u8], scale: [f64; 3]) -> std::result::Result<TriangleMesh, String> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    let loader = mesh_loader::Loader::default();
    let scene = match ext.as_str() {
        "stl" => loader.load_stl_from_slice(bytes, path),
        "dae" => loader.load_collada_from_slice(bytes, path),
        "obj" => loader.load_obj_from_slice(bytes, path),
        other => {
            return Err(format!(
                "unsupported mesh format `.{other}` (STL, COLLADA .dae and OBJ are)"
            ));
        }
    }
    .map_err(|e| format!("cannot decode: {e}"))?;
    let (mut points, mut triangles) = (Vec::new(), Vec::new());
    for m in &scene.meshes {
        let base = points.len() as u32;
        for v in &m.vertices {
            let p = [
                f64::from(v[0]) * scale[0],
                f64::from(v[1]) * scale[1],
                f64::from(v[2]) * scale[2],
            ];
            if !p.iter().all(|c| c.is_finite()) {
                return Err("a vertex is not finite".into());
            }
            points.push(p);
        }
        for f in &m.faces {
            if f.iter().any(|&i| i as usize >= m.vertices.len()) {
                return Err("a face refers to a vertex that does not exist".into());
            }
            triangles.push([base + f[0], base + f[1], base + f[2]]);
        }
    }
    // A mirroring scale turns the triangles inside out.
    if scale[0] * scale[1] * scale[2] < 0.0 {
        for t in &mut triangles {
            t.swap(1, 2);
        }
    }
    Ok((points, triangles))
}

/// The volume a closed, consistently oriented triangle mesh encloses (divergence theorem; the
/// sign tells the orientation).
pub fn enclosed_volume(points: &[[f64; 3]], triangles: &[[u32; 3]]) -> f64 {
    triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| points[i as usize]);
            (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0]))
                / 6.0
        })
        .sum()
}

/// Whether every point lies in at least one part (within 1 µm).
fn covers(parts: &[ConvexPart], points: &[[f64; 3]]) -> bool {
    let planes: Vec<Vec<([f64; 3], f64)>> = parts.iter().map(face_planes).collect();
    points.iter().all(|p| {
        planes.iter().any(|faces| {
            faces
                .iter()
                .all(|(n, d)| n[0] * p[0] + n[1] * p[1] + n[2] * p[2] - d <= 1e-6)
        })
    })
}

/// The outward unit normal and offset of every face of a hull.
fn face_planes(part: &ConvexPart) -> Vec<([f64; 3], f64)> {
    part.triangles
        .iter()
        .filter_map(|t| {
            let [a, b, c] = t.map(|i| part.points[i as usize]);
            let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
            let n = [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ];
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            (len > 1e-15).then(|| {
                let n = [n[0] / len, n[1] / len, n[2] / len];
                (n, n[0] * a[0] + n[1] * a[1] + n[2] * a[2])
            })
        })
        .collect()
}

/// Version of the cache format (and of the rules that make the parts).
const CACHE_VERSION: u32 = 1;
const MAGIC: &[u8; 8] = b"AADHULL\0";

/// FNV-1a 64 of the file, the scale, the options that shape the parts and the format version.
fn cache_key(bytes: &[u8], scale: [f64; 3], opts: &MeshOptions) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |b: &[u8]| {
        for &x in b {
            h ^= u64::from(x);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    eat(bytes);
    for s in scale {
        eat(&s.to_le_bytes());
    }
    eat(&opts.decompose_ratio.to_le_bytes());
    eat(&opts.max_parts.to_le_bytes());
    eat(&CACHE_VERSION.to_le_bytes());
    eat(&(bytes.len() as u64).to_le_bytes());
    h
}

/// The figures of a mesh kept beside its parts in the cache.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Stats {
    vertex_count: usize,
    mesh_volume: f64,
    hull_volume: f64,
}

fn encode_parts(parts: &[ConvexPart], stats: &Stats) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&CACHE_VERSION.to_le_bytes());
    out.extend_from_slice(&(stats.vertex_count as u64).to_le_bytes());
    out.extend_from_slice(&stats.mesh_volume.to_le_bytes());
    out.extend_from_slice(&stats.hull_volume.to_le_bytes());
    out.extend_from_slice(&(parts.len() as u32).to_le_bytes());
    for p in parts {
        out.extend_from_slice(&(p.points.len() as u32).to_le_bytes());
        for v in &p.points {
            for c in v {
                out.extend_from_slice(&c.to_le_bytes());
            }
        }
        out.extend_from_slice(&(p.triangles.len() as u32).to_le_bytes());
        for t in &p.triangles {
            for i in t {
                out.extend_from_slice(&i.to_le_bytes());
            }
        }
    }
    out
}

fn decode_parts(blob: &[u8]) -> Option<(Vec<ConvexPart>, Stats)> {
    let mut r = blob.strip_prefix(MAGIC.as_slice())?;
    let mut take = |n: usize| -> Option<&[u8]> {
        let (a, b) = (r.get(..n)?, r.get(n..)?);
        r = b;
        Some(a)
    };
    let u32_of = |b: &[u8]| u32::from_le_bytes(b.try_into().unwrap_or_default());
    let f64_of = |b: &[u8]| f64::from_le_bytes(b.try_into().unwrap_or_default());
    if u32_of(take(4)?) != CACHE_VERSION {
        return None;
    }
    let vertex_count = u64::from_le_bytes(take(8)?.try_into().ok()?) as usize;
    let mesh_volume = f64_of(take(8)?);
    let hull_volume = f64_of(take(8)?);
    let n = u32_of(take(4)?) as usize;
    let mut parts = Vec::with_capacity(n.min(1024));
    for _ in 0..n {
        let np = u32_of(take(4)?) as usize;
        let mut points = Vec::with_capacity(np.min(1 << 20));
        for _ in 0..np {
            let b = take(24)?;
            points.push([f64_of(&b[..8]), f64_of(&b[8..16]), f64_of(&b[16..])]);
        }
        let nt = u32_of(take(4)?) as usize;
        let mut triangles = Vec::with_capacity(nt.min(1 << 20));
        for _ in 0..nt {
            let b = take(12)?;
            let t = [u32_of(&b[..4]), u32_of(&b[4..8]), u32_of(&b[8..])];
            if t.iter().any(|&i| i as usize >= np) {
                return None;
            }
            triangles.push(t);
        }
        if np < 4 || nt < 4 || !points.iter().flatten().all(|c| c.is_finite()) {
            return None;
        }
        parts.push(ConvexPart { points, triangles });
    }
    let stats = Stats {
        vertex_count,
        mesh_volume,
        hull_volume,
    };
    (r.is_empty() && !parts.is_empty()).then_some((parts, stats))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cache_format_round_trips_and_rejects_damage() {
        let part = crate::math::convex_hull(&[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.2, 0.2, 0.2],
        ])
        .unwrap();
        let stats = Stats {
            vertex_count: 5,
            mesh_volume: 0.1,
            hull_volume: part.volume(),
        };
        let blob = encode_parts(std::slice::from_ref(&part), &stats);
        let (back, s) = decode_parts(&blob).unwrap();
        assert_eq!((back, s), (vec![part.clone()], stats));
        assert!((s.hull_volume - 1.0 / 6.0).abs() < 1e-6, "{s:?}");
        for cut in [0, 8, 20, blob.len() - 1] {
            assert!(decode_parts(&blob[..cut]).is_none(), "{cut}");
        }
        let mut longer = blob.clone();
        longer.push(0);
        assert!(decode_parts(&longer).is_none());
    }

    #[test]
    fn package_names_come_from_package_xml() {
        assert_eq!(
            package_name("<package>\n  <name> hironx_moveit_config </name>\n</package>"),
            Some("hironx_moveit_config")
        );
        assert_eq!(package_name("<package/>"), None);
    }
}
