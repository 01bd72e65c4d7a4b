//! Collision checking with parry3d: self-collision, robot against the environment, distances and
//! straight-line motion validation.
//!
//! [`CollisionModel`] holds the robot's primitives, grouped by the rigid frame of the planning
//! group that carries them (see [`crate::kinematics`]), and the list of pairs still to test after
//! the allowed-collision matrix. Pairs of primitives that ride on the same frame never change
//! relative pose; they are tested once when the robot is loaded. [`CollisionWorld`] adds an
//! environment: primitives on the root frame (the WAIST) are tested against it once, when the
//! world is built.
//!
//! # Performance
//! A check is: frame poses (one isometry product per group joint); world-aligned boxes of links
//! (their frame-aligned box turned with the frame) and of link groups (the union of their links'
//! boxes). Against the environment: for the groups and then the links whose boxes reach an
//! obstacle's, each primitive's world box (its centre and half-extents, one matrix–vector
//! product each), box and exact sphere tests, then parry's exact test. Between two links whose
//! groups' and own world boxes meet, everything happens in the first link's frame, where its primitives' boxes are constant
//! (`visit_bound_pair`): the pose of the second frame in the first (once per frame pair and
//! check), each link's box turned into the other's frame (the six face axes of a
//! separating-axis test of the two), the primitives of each link that reach the other link's
//! box, the second link's near primitives turned into the first frame and their boxes tested
//! against the first link's, then exact sphere-against-primitive rejections, and last the exact
//! test: our own `f64` separating-axis test for two boxes (`boxes_touch`), parry for other
//! pairs. Boxes are much tighter than spheres for the thin boxes of a fitted link. See
//! `docs/PERFORMANCE.md` for measured times.
//!
//! # Two levels
//! A URDF may give a link a second, refined level of primitives (`<collision name="fine/…">`,
//! [`crate::model::REFINED_PREFIX`]): many small boxes fitted tight where a few boxes leave
//! millimetres of slack. The refined level is its own [`CollisionModel`] (links without one keep
//! their first-level primitives there, so both levels have the same link bounds). Each contact
//! the first level finds is confirmed on the refined level for the same link pair (or link and
//! obstacle): a pair is in collision only when **both** levels find it so. Both levels enclose
//! the robot's surface, so no contact of the real geometry is lost, and the answer is at least
//! as tight as the tighter level. A state the first level calls free costs what it cost before;
//! each first-level contact costs one test of the two links' refined primitives, whose bounds
//! are walked as two trees of boxes (the halves `order_by_place` made, in the first link's
//! frame) down to the bound pairs that meet. Contacts and
//! penetrations are the pairs both levels find (at the refined level's depths); distances the
//! larger of the two levels' (both are lower bounds, so the larger is too; it can be below the
//! pairwise answer). Motion bounds use the first level's link spheres, grown at load to cover the
//! refined primitives too.

use std::ops::ControlFlow;
use std::sync::Arc;

use nalgebra::{Point3, Vector3};
use parry3d::shape::SharedShape;

use crate::acm::Acm;
use crate::environment::{Environment, PreparedObstacle};
use crate::error::{Result, RobotError};
use crate::kinematics::GroupChain;
use crate::math::{Iso, parry_shape, to_parry};
use crate::model::{Geometry, Primitive, RobotModel};
use crate::robot::Robot;

/// Default Cartesian resolution of [`CollisionWorld::check_motion`]: no point of any link moves
/// more than this between two checked states.
pub const DEFAULT_MOTION_RESOLUTION: f64 = 0.010;

/// Largest joint change (radians) of one piece of a motion in [`motion_bound`].
pub const MOTION_BOUND_PIECE: f64 = 0.1;

/// One robot collision primitive.
#[derive(Clone)]
pub struct RobotCollider {
    /// The link it belongs to.
    pub link: usize,
    /// The primitive's `<collision name>`, if any.
    pub part: Option<String>,
    /// The group frame it rides on.
    pub frame: usize,
    /// Pose of the parry shape in that frame.
    pub offset: Iso,
    /// The primitive (before parry's axis correction).
    pub primitive: Primitive,
    /// The parry shape.
    pub shape: SharedShape,
    /// Radius of its bounding sphere, centred at `offset.translation`.
    pub radius: f64,
}

/// A sphere, in its link's frame, that contains every primitive of the link.
#[derive(Clone, Debug)]
struct LinkBound {
    frame: usize,
    centre: Point3<f64>,
    radius: f64,
    /// The box aligned with the frame that holds the colliders' frame-aligned boxes (centre,
    /// half-extents).
    box_centre: Vector3<f64>,
    box_half: Vector3<f64>,
    colliders: std::ops::Range<usize>,
}

/// Links of one frame that hang off the frame's base link through the same child (the right arm,
/// the head, one finger...): the broad phase tests groups' boxes before links'.
#[derive(Clone, Debug)]
struct LinkGroup {
    frame: usize,
}

/// A pair of groups and the range of `link_pairs` between their links.
#[derive(Clone, Debug)]
struct GroupPair {
    a: u32,
    b: u32,
    link_pairs: std::ops::Range<usize>,
}

/// One bit per collider of a link bound: a bound holds at most [`MAX_COLLIDERS_PER_BOUND`]
/// colliders. (`u128` doubles the limit for about 10 % more time per check:
/// docs/PERFORMANCE.md.)
type ColliderMask = u64;

/// The most collision primitives (or convex mesh parts) one link bound holds; a link with more
/// gets several bounds (consecutive runs of its colliders), each with its own broad phase.
pub const MAX_COLLIDERS_PER_BOUND: usize = ColliderMask::BITS as usize;

/// Colliders per link bound on a refined level (see "Two levels"): small bounds, so that a
/// confirmation transforms only the primitives near the contact.
pub const REFINED_BOUND_SIZE: usize = 16;

/// Orders `cols` (one link's, on one frame) so that every run of `size` is compact: split at the
/// median of their centres along the axis they spread most, recursively, until a part fits in a
/// run. Stable for equal keys; deterministic.
fn order_by_place(cols: &mut [RobotCollider], size: usize) {
    if cols.len() <= size {
        return;
    }
    let (mut lo, mut hi) = (
        Vector3::repeat(f64::INFINITY),
        Vector3::repeat(f64::NEG_INFINITY),
    );
    for c in cols.iter() {
        lo = lo.inf(&c.offset.translation.vector);
        hi = hi.sup(&c.offset.translation.vector);
    }
    let axis = (hi - lo).imax();
    cols.sort_by(|a, b| {
        a.offset.translation.vector[axis].total_cmp(&b.offset.translation.vector[axis])
    });
    // The first part a whole number of runs, so that runs never straddle the split.
    let runs = cols.len().div_ceil(size);
    let mid = runs.div_ceil(2) * size;
    let (a, b) = cols.split_at_mut(mid.min(cols.len()));
    order_by_place(a, size);
    order_by_place(b, size);
}

#[derive(Clone, Debug)]
struct LinkPair {
    a: u32,
    b: u32,
    /// For the `k`-th collider of link `a`: bit `m` set when it is tested against the `m`-th
    /// collider of link `b`.
    enabled: Vec<ColliderMask>,
}

/// The robot's collision geometry and the pairs to test.
#[derive(Clone)]
pub struct CollisionModel {
    colliders: Vec<RobotCollider>,
    /// Hot copy of `colliders[c].offset.translation`, contiguous.
    col_t: Vec<Vector3<f64>>,
    /// Half-extents of each collider's box aligned with its frame (its frame-aligned bounding
    /// box is centred on `col_t`: every primitive is centred on its origin).
    col_e: Vec<Vector3<f64>>,
    /// Each box collider's half-extents (as its parry shape holds them) and its rotation in its
    /// frame, for the box–box test of [`boxes_touch`]; `None` for other primitives.
    col_box: Vec<Option<(Vector3<f64>, nalgebra::Matrix3<f64>)>>,
    /// Pairs of colliders on different frames whose links are not allowed to collide, grouped by
    /// link pair (see `link_pairs`).
    self_pairs: Vec<[u32; 2]>,
    /// Bounding sphere of each link with geometry, in its frame.
    bounds: Vec<LinkBound>,
    /// Link pairs (indices into `bounds`) with at least one collider pair to test, and the range of
    /// `self_pairs` that belongs to each.
    link_pairs: Vec<LinkPair>,
    /// Groups of links (see [`LinkGroup`]) and the group pairs with link pairs to test;
    /// `link_pairs` is sorted by group pair.
    groups: Vec<LinkGroup>,
    group_pairs: Vec<GroupPair>,
    /// The link bounds (indices into `bounds`) of each group.
    group_bounds: Vec<Vec<u32>>,
    /// Pairs on the same frame (constant relative pose): tested once at load.
    rigid_pairs: Vec<[u32; 2]>,
    /// Colliders on the root frame.
    fixed: Vec<u32>,
    /// For each group joint: the largest distance from its axis origin to any point of any
    /// primitive it moves (1 for a prismatic joint: displacement per metre).
    reach: Vec<f64>,
    /// The bounds of each link (by link index; empty without geometry).
    link_bounds: Vec<Vec<u32>>,
    /// For link bounds `a < b`: the index into `link_pairs` of their pair at `a * bounds + b`,
    /// `u32::MAX` when they have none.
    pair_index: Vec<u32>,
    /// Each link's bounds as a binary tree of boxes aligned with its frame (root first; empty
    /// for a link without geometry): a link of many bounds (a refined level) meets another
    /// link's through the branches that reach each other.
    link_tree: Vec<Vec<TreeNode>>,
}

/// A node of a link's bound tree: the box aligned with the link's frame that holds the boxes of
/// its bounds `link_bounds[link][lo..hi]` (centre, half-extents), and its children (a leaf holds
/// one bound and has none).
#[derive(Clone, Debug)]
struct TreeNode {
    centre: Vector3<f64>,
    half: Vector3<f64>,
    lo: u32,
    hi: u32,
    children: Option<[u32; 2]>,
}

/// The smallest box holding `boxes` (each and the result: centre, half-extents; all aligned
/// with the same axes).
fn enclosing_box(
    boxes: impl IntoIterator<Item = (Vector3<f64>, Vector3<f64>)>,
) -> (Vector3<f64>, Vector3<f64>) {
    let (lo, hi) = enclosing_corners(boxes);
    ((lo + hi) / 2.0, (hi - lo) / 2.0)
}

/// [`enclosing_box`] as its corners (min, max); none: min +∞, max −∞ (a box that meets
/// nothing).
#[inline(always)]
fn enclosing_corners(
    boxes: impl IntoIterator<Item = (Vector3<f64>, Vector3<f64>)>,
) -> (Vector3<f64>, Vector3<f64>) {
    let (mut lo, mut hi) = (
        Vector3::repeat(f64::INFINITY),
        Vector3::repeat(f64::NEG_INFINITY),
    );
    for (c, e) in boxes {
        lo = lo.inf(&(c - e));
        hi = hi.sup(&(c + e));
    }
    (lo, hi)
}

/// The tree of boxes over bounds `list` (in the order [`order_by_place`] made them: halves of the
/// list are halves of the link in space), appended to `nodes`; returns the index of its root.
fn build_tree(
    bounds: &[LinkBound],
    list: &[u32],
    lo: usize,
    hi: usize,
    nodes: &mut Vec<TreeNode>,
) -> u32 {
    let (centre, half) = enclosing_box(list[lo..hi].iter().map(|&b| {
        let lb = &bounds[b as usize];
        (lb.box_centre, lb.box_half)
    }));
    let at = nodes.len();
    nodes.push(TreeNode {
        centre,
        half,
        lo: lo as u32,
        hi: hi as u32,
        children: None,
    });
    if hi - lo > 1 {
        let mid = lo + (hi - lo).div_ceil(2);
        let left = build_tree(bounds, list, lo, mid, nodes);
        let right = build_tree(bounds, list, mid, hi, nodes);
        nodes[at].children = Some([left, right]);
    }
    at as u32
}

impl std::fmt::Debug for CollisionModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CollisionModel")
            .field("colliders", &self.colliders.len())
            .field("self_pairs", &self.self_pairs.len())
            .field("rigid_pairs", &self.rigid_pairs.len())
            .finish()
    }
}

impl CollisionModel {
    /// Builds the collision model of `model` for the frames of `chain`, skipping the pairs `acm`
    /// allows.
    pub fn new(model: &RobotModel, chain: &GroupChain, acm: &Acm) -> Result<Self> {
        Self::with_bound_size(model, chain, acm, MAX_COLLIDERS_PER_BOUND)
    }

    /// [`CollisionModel::new`] with at most `bound_size` colliders per link bound: a link with
    /// more has its colliders ordered by place (split at the median of their centres along the
    /// widest axis, recursively) and cut into runs of at most that many, each a bound of its own
    /// — a bounding-volume hierarchy of one level for links of many small primitives (the
    /// refined level, [`REFINED_BOUND_SIZE`]).
    pub fn with_bound_size(
        model: &RobotModel,
        chain: &GroupChain,
        acm: &Acm,
        bound_size: usize,
    ) -> Result<Self> {
        let bound_size = bound_size.clamp(1, MAX_COLLIDERS_PER_BOUND);
        let mut colliders = Vec::new();
        for (l, link) in model.links().iter().enumerate() {
            for g in &link.collision {
                match g {
                    Geometry::Primitive {
                        name,
                        origin,
                        shape,
                    } => {
                        let (parry, correction) = parry_shape(shape);
                        colliders.push(RobotCollider {
                            link: l,
                            part: name.clone(),
                            frame: chain.link_frame(l),
                            offset: chain.link_offset(l) * origin * correction,
                            primitive: *shape,
                            shape: parry,
                            radius: shape.bounding_radius(),
                        });
                    }
                    Geometry::Mesh { parts, .. } if parts.is_empty() => {
                        return Err(RobotError::MeshCollision(link.name.clone()));
                    }
                    Geometry::Mesh { origin, parts, .. } => {
                        // Each convex part rides on its centre; its bounding sphere stands in
                        // for it where a primitive is needed (cheap rejections, swept voxels):
                        // always at least as large, so every such use stays conservative.
                        for part in parts {
                            let (at, shape, radius) =
                                crate::math::convex_part_collider(part, &link.name)?;
                            colliders.push(RobotCollider {
                                link: l,
                                part: None,
                                frame: chain.link_frame(l),
                                offset: chain.link_offset(l) * origin * at,
                                primitive: Primitive::Sphere { radius },
                                shape,
                                radius,
                            });
                        }
                    }
                }
            }
        }
        // Links of more colliders than a bound holds: ordered by place, so that each run is
        // compact.
        let mut start = 0;
        while start < colliders.len() {
            let link = colliders[start].link;
            let end = start
                + colliders[start..]
                    .iter()
                    .take_while(|c| c.link == link)
                    .count();
            if end - start > bound_size {
                order_by_place(&mut colliders[start..end], bound_size);
            }
            start = end;
        }
        // Half-extents of each collider's box aligned with its frame.
        let col_e: Vec<Vector3<f64>> = colliders.iter().map(frame_half_extents).collect();
        // Colliders are contiguous per link: one bounding sphere per link, or per run of
        // `MAX_COLLIDERS_PER_BOUND` of its colliders.
        let mut bounds: Vec<LinkBound> = Vec::new();
        for (c, col) in colliders.iter().enumerate() {
            match bounds.last_mut() {
                Some(b)
                    if colliders[b.colliders.start].link == col.link
                        && b.colliders.len() < bound_size =>
                {
                    b.colliders.end = c + 1
                }
                _ => bounds.push(LinkBound {
                    frame: col.frame,
                    centre: Point3::origin(),
                    radius: 0.0,
                    box_centre: Vector3::zeros(),
                    box_half: Vector3::zeros(),
                    colliders: c..c + 1,
                }),
            }
        }
        for b in &mut bounds {
            (b.box_centre, b.box_half) = enclosing_box(
                b.colliders
                    .clone()
                    .map(|c| (colliders[c].offset.translation.vector, col_e[c])),
            );
            let cols = &colliders[b.colliders.clone()];
            let n = cols.len() as f64;
            let centre = cols
                .iter()
                .map(|c| c.offset.translation.vector)
                .sum::<Vector3<f64>>()
                / n;
            b.centre = Point3::from(centre);
            b.radius = cols
                .iter()
                .map(|c| (c.offset.translation.vector - centre).norm() + c.radius)
                .fold(0.0, f64::max);
        }
        let mut self_pairs = Vec::new();
        let mut rigid_pairs = Vec::new();
        let mut link_pairs = Vec::new();
        // The matrix's entries by link pair (both ways round, link indices), so that a pair of
        // bounds is resolved without a lookup per primitive pair (a refined level has hundreds of
        // thousands of them).
        type Parts<'a> = Vec<(Option<&'a str>, Option<&'a str>)>;
        let mut by_links: std::collections::HashMap<(usize, usize), Parts> = Default::default();
        // Entries naming a primitive this model does not have (the other level's) match nothing.
        let parts: std::collections::HashSet<(usize, &str)> = colliders
            .iter()
            .filter_map(|c| Some((c.link, c.part.as_deref()?)))
            .collect();
        for (a, b, _) in acm.entries() {
            let (Ok(x), Ok(y)) = (model.link_id(&a.0), model.link_id(&b.0)) else {
                continue;
            };
            let (pa, pb) = (a.1.as_deref(), b.1.as_deref());
            if pa.is_some_and(|p| !parts.contains(&(x, p)))
                || pb.is_some_and(|p| !parts.contains(&(y, p)))
            {
                continue;
            }
            by_links.entry((x, y)).or_default().push((pa, pb));
            by_links.entry((y, x)).or_default().push((pb, pa));
        }
        for (ia, ba) in bounds.iter().enumerate() {
            for (ib, bb) in bounds.iter().enumerate().skip(ia + 1) {
                let (link_a, link_b) = (
                    colliders[ba.colliders.start].link,
                    colliders[bb.colliders.start].link,
                );
                // Two bounds of one link: the same rigid body.
                if link_a == link_b {
                    continue;
                }
                // Which primitive pairs of the two bounds the matrix allows (`Acm::allows_parts`).
                let (na, nb) = (ba.colliders.len(), bb.colliders.len());
                let mut skip = vec![false; na * nb];
                let entries = by_links.get(&(link_a, link_b));
                if entries.is_some_and(|e| e.contains(&(None, None))) {
                    continue;
                }
                for &(pa, pb) in entries.into_iter().flatten() {
                    let named = |c: usize, p: Option<&str>| match p {
                        None => true,
                        Some(p) => colliders[c].part.as_deref() == Some(p),
                    };
                    for (ka, i) in ba.colliders.clone().enumerate() {
                        if !named(i, pa) {
                            continue;
                        }
                        for (kb, j) in bb.colliders.clone().enumerate() {
                            if named(j, pb) {
                                skip[ka * nb + kb] = true;
                            }
                        }
                    }
                }
                let start = self_pairs.len();
                for (ka, i) in ba.colliders.clone().enumerate() {
                    for (kb, j) in bb.colliders.clone().enumerate() {
                        if skip[ka * nb + kb] {
                            continue;
                        }
                        let (a, b) = (&colliders[i], &colliders[j]);
                        if a.frame == b.frame {
                            rigid_pairs.push([i as u32, j as u32]);
                        } else {
                            self_pairs.push([i as u32, j as u32]);
                        }
                    }
                }
                if self_pairs.len() > start {
                    let mut enabled: Vec<ColliderMask> = vec![0; ba.colliders.len()];
                    for &[i, j] in &self_pairs[start..] {
                        let (i, j) = (
                            i as usize - ba.colliders.start,
                            j as usize - bb.colliders.start,
                        );
                        enabled[i] |= 1 << j;
                    }
                    link_pairs.push(LinkPair {
                        a: ia as u32,
                        b: ib as u32,
                        enabled,
                    });
                }
            }
        }
        // Group the links of each frame by the child of the frame's base link they hang from.
        let group_key = |l: usize| -> (usize, usize) {
            let f = chain.link_frame(l);
            let mut path = vec![l];
            let mut cur = l;
            while let Some(j) = model.links()[cur].parent_joint {
                let parent = model.joints()[j].parent;
                if chain.link_frame(parent) != f {
                    break;
                }
                path.push(parent);
                cur = parent;
            }
            // path ends at the base link; the group is the base's child on the path (or the base).
            let key = if path.len() >= 2 {
                path[path.len() - 2]
            } else {
                path[0]
            };
            (f, key)
        };
        let mut group_of_bound = Vec::with_capacity(bounds.len());
        let mut keys: Vec<(usize, usize)> = Vec::new();
        for b in &bounds {
            let k = group_key(colliders[b.colliders.start].link);
            let g = keys.iter().position(|x| *x == k).unwrap_or_else(|| {
                keys.push(k);
                keys.len() - 1
            });
            group_of_bound.push(g);
        }
        let groups: Vec<LinkGroup> = keys.iter().map(|&(frame, _)| LinkGroup { frame }).collect();
        let group_bounds: Vec<Vec<u32>> = (0..groups.len())
            .map(|g| {
                (0..bounds.len())
                    .filter(|&b| group_of_bound[b] == g)
                    .map(|b| b as u32)
                    .collect()
            })
            .collect();
        let gkey = |lp: &LinkPair| {
            let (ga, gb) = (group_of_bound[lp.a as usize], group_of_bound[lp.b as usize]);
            (ga.min(gb), ga.max(gb))
        };
        link_pairs.sort_by_key(|lp| gkey(lp));
        let mut group_pairs: Vec<GroupPair> = Vec::new();
        for (i, lp) in link_pairs.iter().enumerate() {
            let (ga, gb) = gkey(lp);
            match group_pairs.last_mut() {
                Some(gp) if (gp.a as usize, gp.b as usize) == (ga, gb) => gp.link_pairs.end = i + 1,
                _ => group_pairs.push(GroupPair {
                    a: ga as u32,
                    b: gb as u32,
                    link_pairs: i..i + 1,
                }),
            }
        }
        if groups.len() > 64 {
            return Err(RobotError::Model(format!(
                "{} link groups; at most 64 are supported",
                groups.len()
            )));
        }
        let fixed = (0..colliders.len())
            .filter(|&c| colliders[c].frame == 0)
            .map(|c| c as u32)
            .collect();

        // Reach of each group joint: frame-to-frame distances along the chain plus the primitive's
        // offset and bounding radius.
        let n_joints = chain.frame_count() - 1;
        let mut reach = vec![0.0f64; n_joints];
        for (k, r) in reach.iter_mut().enumerate() {
            if chain.is_prismatic(k) {
                *r = 1.0;
                continue;
            }
            let jf = k + 1;
            for c in &colliders {
                if !chain.frame_is_ancestor(jf, c.frame) {
                    continue;
                }
                let mut d = c.offset.translation.vector.norm() + c.radius;
                let mut f = c.frame;
                while f != jf {
                    let kk = f - 1;
                    d += chain.joint_offset(kk).translation.vector.norm() + chain.max_travel(kk);
                    f = chain.parent_of_frame(f);
                }
                *r = r.max(d);
            }
        }
        let mut link_bounds = vec![Vec::new(); model.links().len()];
        for (b, lb) in bounds.iter().enumerate() {
            link_bounds[colliders[lb.colliders.start].link].push(b as u32);
        }
        let mut pair_index = vec![u32::MAX; bounds.len() * bounds.len()];
        for (i, lp) in link_pairs.iter().enumerate() {
            pair_index[lp.a as usize * bounds.len() + lp.b as usize] = i as u32;
        }
        let link_tree = link_bounds
            .iter()
            .map(|list| {
                let mut nodes = Vec::new();
                if !list.is_empty() {
                    build_tree(&bounds, list, 0, list.len(), &mut nodes);
                }
                nodes
            })
            .collect();
        Ok(CollisionModel {
            link_tree,
            link_bounds,
            pair_index,
            col_t: colliders
                .iter()
                .map(|c| c.offset.translation.vector)
                .collect(),
            col_e,
            col_box: colliders.iter().map(box_of).collect(),
            colliders,
            self_pairs,
            bounds,
            link_pairs,
            groups,
            group_pairs,
            group_bounds,
            rigid_pairs,
            fixed,
            reach,
        })
    }

    /// Grows this model's link bounding spheres and joint reaches to cover `other`'s colliders
    /// on the same links (the refined level of the same robot), so that motion bounds computed on
    /// this model hold for both. A link of `other` this model has no bound for is left out:
    /// a refined level only refines links that have a first level.
    pub(crate) fn cover(&mut self, other: &CollisionModel) -> Result<()> {
        // The levels have geometry on the same links: a first-level contact names its refined
        // link pair.
        let links = |m: &CollisionModel| -> Vec<bool> {
            m.link_bounds.iter().map(|b| !b.is_empty()).collect()
        };
        if links(self) != links(other) {
            return Err(RobotError::Model(
                "the refined level's links with geometry differ from the first level's".into(),
            ));
        }
        for b in &mut self.bounds {
            let link = self.colliders[b.colliders.start].link;
            for c in other.colliders.iter().filter(|c| c.link == link) {
                let d = (c.offset.translation.vector - b.centre.coords).norm() + c.radius;
                b.radius = b.radius.max(d);
            }
        }
        for (r, o) in self.reach.iter_mut().zip(&other.reach) {
            *r = r.max(*o);
        }
        Ok(())
    }

    /// The pair of link bounds `a < b`, if it has primitive pairs to test.
    fn pair_of(&self, a: usize, b: usize) -> Option<&LinkPair> {
        match self.pair_index[a * self.bounds.len() + b] {
            u32::MAX => None,
            i => Some(&self.link_pairs[i as usize]),
        }
    }

    /// All primitives.
    pub fn colliders(&self) -> &[RobotCollider] {
        &self.colliders
    }

    /// Number of primitive pairs the self-collision check may test.
    pub fn self_pair_count(&self) -> usize {
        self.self_pairs.len()
    }

    /// Number of link pairs the self-collision broad phase tests.
    pub fn link_pair_count(&self) -> usize {
        self.link_pairs.len()
    }

    /// The per-joint reach used to bound motion (see [`CollisionWorld::check_motion`]).
    pub fn reach(&self) -> &[f64] {
        &self.reach
    }

    /// The link pairs (by index) with primitives that can never move apart and collide at the
    /// fixed pose.
    pub(crate) fn rigid_contacts(&self) -> Vec<(usize, usize)> {
        let mut out: Vec<(usize, usize)> = self
            .rigid_pairs
            .iter()
            .filter_map(|&[i, j]| {
                let (a, b) = (&self.colliders[i as usize], &self.colliders[j as usize]);
                intersects(&a.offset, &a.shape, &b.offset, &b.shape).then_some((a.link, b.link))
            })
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    }

    /// Fails if two primitives that can never move apart collide at the fixed pose.
    pub(crate) fn check_rigid_pairs(&self, robot: &Robot) -> Result<()> {
        for &[i, j] in &self.rigid_pairs {
            let (a, b) = (&self.colliders[i as usize], &self.colliders[j as usize]);
            // Bounding spheres apart: apart (most pairs of a refined level).
            let gap = (a.offset.translation.vector - b.offset.translation.vector).norm();
            if gap <= a.radius + b.radius && intersects(&a.offset, &a.shape, &b.offset, &b.shape) {
                let links = robot.model().links();
                let label = |c: &RobotCollider| match &c.part {
                    Some(p) => format!("{} ({p})", links[c.link].name),
                    None => links[c.link].name.clone(),
                };
                return Err(RobotError::FixedPoseInCollision(label(a), label(b)));
            }
        }
        Ok(())
    }
}

/// A pair [`CollisionWorld::visit_near_pairs`] visits: a robot primitive and an obstacle or
/// another robot primitive, placed.
struct NearPair<'a> {
    pose_a: &'a Iso,
    shape_a: &'a SharedShape,
    link_a: usize,
    pose_b: &'a Iso,
    shape_b: &'a SharedShape,
    name_b: &'a str,
    environment: bool,
}

fn intersects(p1: &Iso, s1: &SharedShape, p2: &Iso, s2: &SharedShape) -> bool {
    // Every pair of our primitives is supported by parry's default dispatcher; treat an
    // unsupported pair as a collision (never as free).
    parry3d::query::intersection_test(&to_parry(p1), s1.as_ref(), &to_parry(p2), s2.as_ref())
        .unwrap_or(true)
}

/// The distance between two posed shapes (metres; 0 when they touch or an unsupported pair).
/// Two boxes are measured exactly ([`box_distance`]): parry's own `query::distance` (0.25)
/// overestimates the gap between two boxes in some poses — by 30 mm where HIRO's finger boxes
/// were 3.6 mm from the mug's handle (dimforge/parry#431, fixed after 0.29) —, and its GJK by up to
/// 4 mm on random pairs (`box_distances_are_the_gap_between_the_boxes`). Other pairs: parry.
pub fn shape_distance(p1: &Iso, s1: &SharedShape, p2: &Iso, s2: &SharedShape) -> f64 {
    if let (Some(c1), Some(c2)) = (s1.as_cuboid(), s2.as_cuboid()) {
        let h = |c: &parry3d::shape::Cuboid| {
            Vector3::new(
                f64::from(c.half_extents.x),
                f64::from(c.half_extents.y),
                f64::from(c.half_extents.z),
            )
        };
        return box_distance(p1, &h(c1), p2, &h(c2));
    }
    parry3d::query::distance(&to_parry(p1), s1.as_ref(), &to_parry(p2), s2.as_ref())
        .map(f64::from)
        .unwrap_or(0.0)
}

/// The exact distance between two boxes (centred at their poses, half-extents `h1`, `h2`), in
/// f64; 0 when they overlap (separating axes). Apart, the closest points of two convex
/// polyhedra lie on a vertex and a face or on two edges: the smallest of the corners' distances
/// to the other box and of the edges' distances to each other.
pub fn box_distance(p1: &Iso, h1: &Vector3<f64>, p2: &Iso, h2: &Vector3<f64>) -> f64 {
    let r1 = p1.rotation.to_rotation_matrix();
    let r2 = p2.rotation.to_rotation_matrix();
    let (a, b) = (r1.matrix(), r2.matrix());
    let d = p2.translation.vector - p1.translation.vector;
    // Overlap: no separating axis among the 15.
    let separated = (0..15).any(|k| {
        let ax: Vector3<f64> = match k {
            0..=2 => a.column(k).into(),
            3..=5 => b.column(k - 3).into(),
            _ => a.column((k - 6) / 3).cross(&b.column((k - 6) % 3)),
        };
        let n = ax.norm();
        if n < 1e-12 {
            return false;
        }
        let ax = ax / n;
        let e1: f64 = (0..3).map(|i| h1[i] * a.column(i).dot(&ax).abs()).sum();
        let e2: f64 = (0..3).map(|i| h2[i] * b.column(i).dot(&ax).abs()).sum();
        d.dot(&ax).abs() > e1 + e2
    });
    if !separated {
        return 0.0;
    }
    let corners = |p: &Iso, h: &Vector3<f64>| -> [Vector3<f64>; 8] {
        std::array::from_fn(|k| {
            let l = Vector3::new(
                if k & 1 == 0 { -h.x } else { h.x },
                if k & 2 == 0 { -h.y } else { h.y },
                if k & 4 == 0 { -h.z } else { h.z },
            );
            p * nalgebra::Point3::from(l)
        })
        .map(|p| p.coords)
    };
    let to_box = |q: &Vector3<f64>, p: &Iso, h: &Vector3<f64>| {
        let l = p
            .inverse_transform_point(&nalgebra::Point3::from(*q))
            .coords;
        (l - Vector3::new(
            l.x.clamp(-h.x, h.x),
            l.y.clamp(-h.y, h.y),
            l.z.clamp(-h.z, h.z),
        ))
        .norm()
    };
    let (c1, c2) = (corners(p1, h1), corners(p2, h2));
    let mut best = f64::INFINITY;
    for q in &c1 {
        best = best.min(to_box(q, p2, h2));
    }
    for q in &c2 {
        best = best.min(to_box(q, p1, h1));
    }
    // The 12 edges: corner pairs differing in one bit.
    let edges = |c: &[Vector3<f64>; 8]| -> Vec<(Vector3<f64>, Vector3<f64>)> {
        let mut e = Vec::with_capacity(12);
        for k in 0..8usize {
            for bit in [1usize, 2, 4] {
                if k & bit == 0 {
                    e.push((c[k], c[k | bit]));
                }
            }
        }
        e
    };
    for (a0, a1) in edges(&c1) {
        for (b0, b1) in edges(&c2) {
            best = best.min(segment_distance(&a0, &a1, &b0, &b1));
        }
    }
    best
}

/// Distance between segments `p0`–`p1` and `q0`–`q1` (Ericson, Real-Time Collision Detection,
/// 5.1.9).
fn segment_distance(
    p0: &Vector3<f64>,
    p1: &Vector3<f64>,
    q0: &Vector3<f64>,
    q1: &Vector3<f64>,
) -> f64 {
    let (d1, d2, r) = (p1 - p0, q1 - q0, p0 - q0);
    let (a, e, f) = (d1.dot(&d1), d2.dot(&d2), d2.dot(&r));
    let (s, t) = if a <= 1e-18 && e <= 1e-18 {
        (0.0, 0.0)
    } else if a <= 1e-18 {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = d1.dot(&r);
        if e <= 1e-18 {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = d1.dot(&d2);
            let denom = a * e - b * b;
            let mut s = if denom > 1e-18 {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t = (b * s + f) / e;
            if t < 0.0 {
                t = 0.0;
                s = (-c / a).clamp(0.0, 1.0);
            } else if t > 1.0 {
                t = 1.0;
                s = ((b - c) / a).clamp(0.0, 1.0);
            }
            (s, t)
        }
    };
    ((p0 + d1 * s) - (q0 + d2 * t)).norm()
}

/// How deep a colliding pair interpenetrates.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Penetration {
    /// The pair.
    pub contact: Contact,
    /// The depth, metres (0 when touching).
    pub depth: f64,
}

fn depth(p1: &Iso, s1: &SharedShape, p2: &Iso, s2: &SharedShape) -> f64 {
    match parry3d::query::contact(&to_parry(p1), s1.as_ref(), &to_parry(p2), s2.as_ref(), 0.0) {
        Ok(Some(c)) => f64::from(-c.dist).max(0.0),
        // No contact though the intersection test said they meet (the depth query failed):
        // and unsupported pairs: never called slight.
        Ok(None) | Err(_) => f64::INFINITY,
    }
}

/// What collides with what.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
pub struct Contact {
    /// A robot link.
    pub a: String,
    /// Another robot link, or an obstacle.
    pub b: String,
    /// `true` when `b` is an obstacle, `false` for self-collision.
    pub environment: bool,
}

/// The result of a distance query.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct DistanceReport {
    /// Smallest distance between any two bodies that are checked (0 when in collision).
    pub distance: f64,
    /// The robot link of the closest pair.
    pub a: String,
    /// The other body of the closest pair.
    pub b: String,
    /// Whether `b` is an obstacle.
    pub environment: bool,
}

/// The result of [`CollisionWorld::check_motion`].
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct MotionCheck {
    /// Whether every checked state is collision-free.
    pub valid: bool,
    /// How many states were checked.
    pub states_checked: usize,
    /// Number of interpolation steps the resolution requires (states = steps + 1 when valid,
    /// plus the close obstacles' pass in a world made by
    /// [`CollisionWorld::with_close_margin`]).
    pub steps: usize,
    /// The interpolation parameter in `[0, 1]` of the first invalid state found, if any.
    pub invalid_at: Option<f64>,
}

/// Reusable buffers for checks (one per thread).
#[derive(Clone, Debug)]
pub struct Scratch {
    frames: Vec<Iso>,
    /// The rotation of each frame as a matrix.
    rot: Vec<nalgebra::Matrix3<f64>>,
    /// Each link group's world-aligned box (min, max corners): the union of its links' boxes.
    group_boxes: Vec<(Vector3<f64>, Vector3<f64>)>,
    /// World centre of each collider's bounding sphere, valid when its link's stamp is current.
    collider_centres: Vec<Point3<f64>>,
    /// World half-extents of each collider's world-aligned bounding box (about its centre),
    /// valid with its centre.
    collider_extents: Vec<Vector3<f64>>,
    /// World-aligned bounding box of each link's colliders (centre, half-extents), valid with
    /// its colliders' centres.
    link_boxes: Vec<(Vector3<f64>, Vector3<f64>)>,
    link_stamp: Vec<u32>,
    stamp: u32,
    q: Vec<f64>,
    /// Frames of a motion's piece ends (for its step bound).
    motion_frames: Vec<Iso>,
    /// The refined level's buffers, when the world has one.
    refined: Option<Box<Scratch>>,
    /// First-level contacts (link bound, other bound or `u32::MAX - obstacle`) the refined level
    /// cleared in the current check.
    cleared: Vec<(u32, u32)>,
    /// The pose of frame `b` in frame `a`'s coordinates at `a * frames + b`, valid when
    /// `rel_stamp` there is `stamp`.
    rel: Vec<Rel>,
    rel_stamp: Vec<u32>,
    /// A bound pair's buffers ([`visit_bound_pair`]): the second bound's colliders' centres and
    /// half-extents in the first bound's frame.
    pair: Box<[(Vector3<f64>, Vector3<f64>); MAX_COLLIDERS_PER_BOUND]>,
    /// Node pairs of a refined link pair's tree walk.
    walk: NodeStack,
}

/// The pose of one frame in another's coordinates (`x_a = r · x_b + t`), and `|r|` (turns a
/// box's half-extents into those of the box aligned with the other frame that holds it).
#[derive(Clone, Copy, Debug)]
struct Rel {
    r: nalgebra::Matrix3<f64>,
    t: Vector3<f64>,
    abs: nalgebra::Matrix3<f64>,
}

/// A frame pair's tree walk ([`CollisionWorld::pair_hits`]): node pairs still to test.
type NodeStack = Vec<(u32, u32)>;

impl Rel {
    /// A box of frame `b` (centre, half-extents), as a box aligned with frame `a` that holds it.
    #[inline(always)]
    fn box_in_a(&self, c: &Vector3<f64>, e: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        (self.r * c + self.t, self.abs * e)
    }

    /// A box of frame `a`, as a box aligned with frame `b` that holds it.
    #[inline(always)]
    fn box_in_b(&self, c: &Vector3<f64>, e: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        (self.r.tr_mul(&(c - self.t)), self.abs.tr_mul(e))
    }
}

impl Scratch {
    /// Starts a check: stamps every cached placement stale.
    fn next_stamp(&mut self) {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.link_stamp.fill(0);
            self.rel_stamp.fill(0);
            self.stamp = 1;
        }
    }

    /// The pose of frame `b` in frame `a`'s coordinates at this check's frames (once per check
    /// and ordered pair).
    #[inline(always)]
    fn rel(&mut self, a: usize, b: usize) -> Rel {
        // A new scratch's cache holds stamp 0, which `next_stamp` never leaves current.
        debug_assert_ne!(
            self.stamp, 0,
            "a check places its frame pairs after next_stamp"
        );
        let k = a * self.frames.len() + b;
        if self.rel_stamp[k] != self.stamp {
            self.rel_stamp[k] = self.stamp;
            let (ra, rb) = (&self.rot[a], &self.rot[b]);
            let d = self.frames[b].translation.vector - self.frames[a].translation.vector;
            let r = ra.tr_mul(rb);
            self.rel[k] = Rel {
                r,
                t: ra.tr_mul(&d),
                abs: r.abs(),
            };
        }
        self.rel[k]
    }
}

/// A robot in an environment: answers "is this configuration free?" and related queries.
/// Immutable and `Send + Sync`; share it between planner threads.
#[derive(Clone, Debug)]
pub struct CollisionWorld {
    robot: Arc<Robot>,
    obstacles: Vec<PreparedObstacle>,
    /// Collisions between root-frame primitives and obstacles (constant for this world).
    static_contacts: Vec<Contact>,
    /// (link group, obstacle, link bounds of the group) that can meet in some configuration:
    /// every moving link against every obstacle, less the pairs ruled out once per world (see
    /// `env_pair_possible`), grouped so that one box test can skip a whole group.
    env_pairs: Vec<(u32, u32, Vec<u32>)>,
    /// The bounding box of all obstacles: a group that misses it misses every obstacle.
    scene_min: Vector3<f64>,
    scene_max: Vector3<f64>,
    /// The same world on the robot's refined level ([`Robot::refined`]): a state is in
    /// collision only when both levels say so (see "Two levels" in the module docs).
    refined: Option<Box<CollisionWorld>>,
    /// A root-frame link is in an obstacle on both levels: nothing is free.
    static_blocked: bool,
    /// The obstacles given a smaller margin ([`CollisionWorld::with_close_margin`]) alone.
    close: Option<Box<Close>>,
}

/// The close obstacles of [`CollisionWorld::with_close_margin`], alone.
#[derive(Clone, Debug)]
struct Close {
    /// Grown by the world's margin: a motion interval whose ends are free here is free of them.
    coarse: CollisionWorld,
    /// Grown by the close margin, checked at `resolution` where the coarse one is not free.
    fine: CollisionWorld,
    /// The world's margin.
    margin: f64,
    /// Twice the close margin.
    resolution: f64,
}

enum Visit {
    Stop,
    Continue,
    /// Done with this link and obstacle, or this link pair: on to the next.
    NextPair,
}

/// What a first-level contact of a link is with: an obstacle (index) or another link.
#[derive(Clone, Copy)]
enum Other {
    Obstacle(usize),
    Link(usize),
}

impl CollisionWorld {
    /// Validates `env` and builds the world.
    pub fn new(robot: Arc<Robot>, env: &Environment) -> Result<Self> {
        Self::with_margin(robot, env, 0.0, |_| false)
    }

    /// Like [`CollisionWorld::new`], with the obstacles for which `grow(name)` holds grown by
    /// `margin` metres for the validity checks (`distance` measures to the exact shapes). Leave the
    /// object to be grasped exact: a grasp needs the fingers closer to it than any margin.
    ///
    /// A planner that checks motions at Cartesian resolution `r` against obstacles grown by `r / 2`
    /// gets motions that are free of the exact obstacles at *every* intermediate state: any point
    /// between two checked states is within `r / 2` of where it was at one of them.
    pub fn with_margin(
        robot: Arc<Robot>,
        env: &Environment,
        margin: f64,
        grow: impl Fn(&str) -> bool,
    ) -> Result<Self> {
        crate::environment::check_margin("margin", margin)?;
        Self::build(robot, env, &|name| if grow(name) { margin } else { 0.0 })
    }

    /// Like [`CollisionWorld::with_margin`] with every obstacle grown by `margin`, except those
    /// for which `close(name)` holds, grown by the smaller `close_margin`: the object a hand
    /// closes around, whose surface the fingers come within a fraction of a millimetre of.
    ///
    /// The proof of [`CollisionWorld::with_margin`] is kept for both: a motion checked at
    /// resolution `r` (`r / 2` = `margin`) is also checked against the close obstacles alone
    /// (environment only) at resolution `2 · close_margin`, so that every intermediate state is
    /// free of their exact shapes too. That pass costs a forward kinematics and a few sphere
    /// tests per state.
    pub fn with_close_margin(
        robot: Arc<Robot>,
        env: &Environment,
        margin: f64,
        close: impl Fn(&str) -> bool,
        close_margin: f64,
    ) -> Result<Self> {
        crate::environment::check_margin("margin", margin)?;
        crate::environment::check_margin("close_margin", close_margin)?;
        if close_margin <= 0.0 || close_margin > margin {
            return Err(RobotError::InvalidValue {
                field: "close_margin".into(),
                message: format!("must be in (0, margin = {margin}], got {close_margin}"),
            });
        }
        let mut world = Self::build(robot.clone(), env, &|name| {
            if close(name) { close_margin } else { margin }
        })?;
        let only = Environment {
            obstacles: env
                .obstacles
                .iter()
                .filter(|o| close(&o.name))
                .cloned()
                .collect(),
        };
        if !only.obstacles.is_empty() {
            world.close = Some(Box::new(Close {
                coarse: Self::build(robot.clone(), &only, &|_| margin)?,
                fine: Self::build(robot, &only, &|_| close_margin)?,
                margin,
                resolution: 2.0 * close_margin,
            }));
        }
        Ok(world)
    }

    fn build(
        robot: Arc<Robot>,
        env: &Environment,
        margin_of: &dyn Fn(&str) -> f64,
    ) -> Result<Self> {
        let refined = match robot.refined() {
            Some(r) => Some(Box::new(Self::build(r.clone(), env, margin_of)?)),
            None => None,
        };
        let obstacles = env.prepare_with_margins(margin_of)?;
        let cm = robot.collision_model();
        let mut static_contacts = Vec::new();
        for &c in &cm.fixed {
            let col = &cm.colliders[c as usize];
            for o in &obstacles {
                if intersects(&col.offset, &col.shape, &o.pose, &o.check_shape) {
                    static_contacts.push(Contact {
                        a: robot.model().links()[col.link].name.clone(),
                        b: o.name.clone(),
                        environment: true,
                    });
                }
            }
        }
        static_contacts.sort();
        static_contacts.dedup();
        let mut env_pairs = Vec::new();
        for (g, members) in cm.group_bounds.iter().enumerate() {
            if cm.groups[g].frame == 0 {
                continue;
            }
            for (oi, o) in obstacles.iter().enumerate() {
                let possible: Vec<u32> = members
                    .iter()
                    .copied()
                    .filter(|&b| env_pair_possible(robot.chain(), &cm.bounds[b as usize], o))
                    .collect();
                if !possible.is_empty() {
                    env_pairs.push((g as u32, oi as u32, possible));
                }
            }
        }
        let scene_min = obstacles
            .iter()
            .fold(Vector3::repeat(f64::INFINITY), |m, o| m.inf(&o.aabb_min));
        let scene_max = obstacles
            .iter()
            .fold(Vector3::repeat(f64::NEG_INFINITY), |m, o| {
                m.sup(&o.aabb_max)
            });
        let static_blocked = !static_contacts.is_empty()
            && refined.as_ref().is_none_or(|w| {
                w.static_contacts
                    .iter()
                    .any(|c| static_contacts.contains(c))
            });
        Ok(CollisionWorld {
            robot,
            obstacles,
            static_contacts,
            env_pairs,
            scene_min,
            scene_max,
            refined,
            static_blocked,
            close: None,
        })
    }

    /// The robot.
    pub fn robot(&self) -> &Arc<Robot> {
        &self.robot
    }

    /// The prepared obstacles.
    pub fn obstacles(&self) -> &[PreparedObstacle] {
        &self.obstacles
    }

    /// Fresh buffers sized for this robot.
    pub fn scratch(&self) -> Scratch {
        let cm = self.robot.collision_model();
        Scratch {
            frames: vec![Iso::identity(); self.robot.chain().frame_count()],
            rot: vec![nalgebra::Matrix3::identity(); self.robot.chain().frame_count()],
            group_boxes: vec![(Vector3::zeros(), Vector3::zeros()); cm.groups.len()],
            collider_centres: vec![Point3::origin(); cm.colliders.len()],
            collider_extents: vec![Vector3::zeros(); cm.colliders.len()],
            link_boxes: vec![(Vector3::zeros(), Vector3::zeros()); cm.bounds.len()],
            link_stamp: vec![0; cm.bounds.len()],
            stamp: 0,
            q: vec![0.0; self.robot.dof()],
            motion_frames: vec![Iso::identity(); self.robot.chain().frame_count()],
            refined: self.refined.as_ref().map(|w| Box::new(w.scratch())),
            cleared: Vec::new(),
            rel: vec![
                Rel {
                    r: nalgebra::Matrix3::identity(),
                    t: Vector3::zeros(),
                    abs: nalgebra::Matrix3::identity(),
                };
                self.robot.chain().frame_count().pow(2)
            ],
            rel_stamp: vec![0; self.robot.chain().frame_count().pow(2)],
            pair: Box::new([(Vector3::zeros(), Vector3::zeros()); MAX_COLLIDERS_PER_BOUND]),
            walk: Vec::new(),
        }
    }

    /// Whether configuration `q` is free of self- and environment collisions.
    /// Validates `q` (length, finite, limits).
    pub fn is_valid(&self, q: &[f64]) -> Result<bool> {
        self.robot.validate("joints", q)?;
        Ok(self.is_valid_unchecked(q, &mut self.scratch()))
    }

    /// The hot path of [`CollisionWorld::is_valid`]: `q` must already be valid for the group.
    pub fn is_valid_unchecked(&self, q: &[f64], s: &mut Scratch) -> bool {
        self.is_free_unchecked(q, s, true)
    }

    /// Like [`CollisionWorld::is_valid_unchecked`], checking the environment only (not
    /// self-collision): for a path whose self-collision was checked when it was made, checked
    /// again in a new scene.
    pub fn is_free_of_environment_unchecked(&self, q: &[f64], s: &mut Scratch) -> bool {
        self.is_free_unchecked(q, s, false)
    }

    fn is_free_unchecked(&self, q: &[f64], s: &mut Scratch, self_pairs: bool) -> bool {
        if self.static_blocked {
            return false;
        }
        let (Some(fine), Some(mut rs)) =
            (&self.refined, self.refined.as_ref().and(s.refined.take()))
        else {
            let mut hit = false;
            self.visit_collisions(q, s, self_pairs, |_, _, _, _| {
                hit = true;
                Visit::Stop
            });
            return !hit;
        };
        // Each first-level contact is confirmed on the refined level for its link pair (or link
        // and obstacle), once per pair and check; the refined level's buffers take this check's
        // frames when first needed.
        let cm = self.robot.collision_model();
        let mut cleared = std::mem::take(&mut s.cleared);
        cleared.clear();
        let mut synced = false;
        let mut hit = false;
        self.visit_collisions(q, s, self_pairs, |sc, a, b, env| {
            let la = cm.colliders[a].link;
            let key = if env {
                (la as u32, u32::MAX - b as u32)
            } else {
                (la as u32, cm.colliders[b].link as u32)
            };
            if cleared.contains(&key) {
                return Visit::NextPair;
            }
            if !synced {
                rs.frames.copy_from_slice(&sc.frames);
                rs.rot.copy_from_slice(&sc.rot);
                rs.next_stamp();
                synced = true;
            }
            let other = if env {
                Other::Obstacle(b)
            } else {
                Other::Link(cm.colliders[b].link)
            };
            if fine.pair_hits(&mut rs, la, other) {
                hit = true;
                Visit::Stop
            } else {
                cleared.push(key);
                Visit::NextPair
            }
        });
        s.cleared = cleared;
        s.refined = Some(rs);
        !hit
    }

    /// Whether link `link`'s primitives touch `other` (an obstacle or another link) at the state
    /// `s` holds the frames of (this level's collider centres computed as needed, `s.stamp`
    /// current): the refined level's confirmation of a first-level contact.
    fn pair_hits(&self, s: &mut Scratch, link: usize, other: Other) -> bool {
        let cm = self.robot.collision_model();
        match other {
            Other::Obstacle(oi) => {
                let o = &self.obstacles[oi];
                let (oc, oe) = (
                    (o.aabb_min + o.aabb_max) / 2.0,
                    (o.aabb_max - o.aabb_min) / 2.0,
                );
                cm.link_bounds[link].iter().any(|&b| {
                    let b = b as usize;
                    let lb = &cm.bounds[b];
                    let (rot, t) = (s.rot[lb.frame], s.frames[lb.frame].translation.vector);
                    let (bc, be) = (rot * lb.box_centre + t, rot.abs() * lb.box_half);
                    if !boxes_overlap(&bc, &be, &oc, &oe) {
                        return false;
                    }
                    ensure(cm, s, b);
                    cm.bounds[b].colliders.clone().any(|c| {
                        let col = &cm.colliders[c];
                        let cc = s.collider_centres[c];
                        boxes_overlap(&cc.coords, &s.collider_extents[c], &oc, &oe)
                            && sphere_box_sq_distance(&cc.coords, &o.aabb_min, &o.aabb_max)
                                <= col.radius * col.radius
                            && !sphere_misses(&o.primitive, &o.pose, &cc, col.radius + o.margin)
                            && intersects(
                                &(s.frames[col.frame] * col.offset),
                                &col.shape,
                                &o.pose,
                                &o.check_shape,
                            )
                    })
                })
            }
            Other::Link(other) => {
                // The two links' bound trees, walked in the first link's frame: a node pair goes
                // on when the second node's box, turned, meets the first's; the larger node is
                // split; two leaves are a bound pair, tested as the first level tests its pairs.
                let (ta, tb) = (&cm.link_tree[link], &cm.link_tree[other]);
                let (la, lb) = (&cm.link_bounds[link], &cm.link_bounds[other]);
                let rel = s.rel(
                    cm.bounds[la[0] as usize].frame,
                    cm.bounds[lb[0] as usize].frame,
                );
                let mut walk = std::mem::take(&mut s.walk);
                walk.clear();
                walk.push((0, 0));
                let mut hit = false;
                while let Some((na, nb)) = walk.pop() {
                    let (a, b) = (&ta[na as usize], &tb[nb as usize]);
                    let (cb, eb) = rel.box_in_a(&b.centre, &b.half);
                    if !boxes_overlap(&a.centre, &a.half, &cb, &eb) {
                        continue;
                    }
                    match (a.children, b.children) {
                        (None, None) => {
                            let (x, y) = (la[a.lo as usize], lb[b.lo as usize]);
                            let Some(lp) = cm.pair_of(x.min(y) as usize, x.max(y) as usize) else {
                                continue;
                            };
                            if let Visit::Stop = visit_bound_pair(cm, s, lp, |_, _, _| Visit::Stop)
                            {
                                hit = true;
                                break;
                            }
                        }
                        (Some([l, r]), None) => walk.extend([(l, nb), (r, nb)]),
                        (None, Some([l, r])) => walk.extend([(na, l), (na, r)]),
                        (Some([al, ar]), Some([bl, br])) => {
                            if a.hi - a.lo >= b.hi - b.lo {
                                walk.extend([(al, nb), (ar, nb)]);
                            } else {
                                walk.extend([(na, bl), (na, br)]);
                            }
                        }
                    }
                }
                s.walk = walk;
                hit
            }
        }
    }

    /// Every colliding pair at `q` (robot link names; obstacle names for the environment). With a
    /// refined level, the pairs both levels find.
    pub fn contacts(&self, q: &[f64]) -> Result<Vec<Contact>> {
        let first = self.level_contacts(q)?;
        match &self.refined {
            Some(w) if !first.is_empty() => Ok(w
                .level_contacts(q)?
                .into_iter()
                .filter(|c| first.contains(c))
                .collect()),
            _ => Ok(first),
        }
    }

    fn level_contacts(&self, q: &[f64]) -> Result<Vec<Contact>> {
        self.robot.validate("joints", q)?;
        let links = self.robot.model().links();
        let cm = self.robot.collision_model();
        let mut out = self.static_contacts.clone();
        self.visit_collisions(q, &mut self.scratch(), true, |_, a, b, env| {
            let an = links[cm.colliders[a].link].name.clone();
            let (bn, environment) = if env {
                (self.obstacles[b].name.clone(), true)
            } else {
                (links[cm.colliders[b].link].name.clone(), false)
            };
            out.push(Contact {
                a: an,
                b: bn,
                environment,
            });
            Visit::Continue
        });
        out.sort();
        out.dedup();
        Ok(out)
    }

    /// Every colliding pair at `q` with its penetration depth (metres; against the exact
    /// obstacles, `shape`, not the grown `check_shape`), deepest first. A pair the depth query
    /// does not support, or a static link in an obstacle, has depth infinity (never "slight").
    /// With a refined level, the pairs both levels find, at the refined level's depths.
    pub fn penetrations(&self, q: &[f64]) -> Result<Vec<Penetration>> {
        let first = self.level_penetrations(q)?;
        match &self.refined {
            Some(w) if !first.is_empty() => Ok(w
                .level_penetrations(q)?
                .into_iter()
                .filter(|p| first.iter().any(|f| f.contact == p.contact))
                .collect()),
            _ => Ok(first),
        }
    }

    fn level_penetrations(&self, q: &[f64]) -> Result<Vec<Penetration>> {
        self.robot.validate("joints", q)?;
        let links = self.robot.model().links();
        let cm = self.robot.collision_model();
        let mut pairs = Vec::new();
        let mut s = self.scratch();
        self.visit_collisions(q, &mut s, true, |_, a, b, env| {
            pairs.push((a, b, env));
            Visit::Continue
        });
        self.robot.chain().frames_into(q, &mut s.frames);
        let pose = |c: &RobotCollider| s.frames[c.frame] * c.offset;
        let mut out: Vec<Penetration> = self
            .static_contacts
            .iter()
            .map(|c| Penetration {
                contact: c.clone(),
                depth: f64::INFINITY,
            })
            .collect();
        for (a, b, env) in pairs {
            let ca = &cm.colliders[a];
            let (depth, bn) = if env {
                let o = &self.obstacles[b];
                (
                    depth(&pose(ca), &ca.shape, &o.pose, &o.shape),
                    o.name.clone(),
                )
            } else {
                let cb = &cm.colliders[b];
                (
                    depth(&pose(ca), &ca.shape, &pose(cb), &cb.shape),
                    links[cb.link].name.clone(),
                )
            };
            out.push(Penetration {
                contact: Contact {
                    a: links[ca.link].name.clone(),
                    b: bn,
                    environment: env,
                },
                depth,
            });
        }
        out.sort_by(|x, y| {
            y.depth
                .total_cmp(&x.depth)
                .then_with(|| x.contact.cmp(&y.contact))
        });
        Ok(out)
    }

    fn visit_collisions(
        &self,
        q: &[f64],
        s: &mut Scratch,
        self_pairs: bool,
        mut f: impl FnMut(&Scratch, usize, usize, bool) -> Visit,
    ) {
        let chain = self.robot.chain();
        let cm = self.robot.collision_model();
        chain.frames_into(q, &mut s.frames);
        // Rotation matrices transform points in half the operations of quaternions.
        for (r, f) in s.rot.iter_mut().zip(&s.frames) {
            *r = f.rotation.to_rotation_matrix().into_inner();
        }
        for (b, lb) in cm.bounds.iter().enumerate() {
            let (rot, t) = (s.rot[lb.frame], s.frames[lb.frame].translation.vector);
            // The link's frame-aligned box, turned: a little looser than the union of its
            // colliders' world boxes, at the cost of one transform.
            s.link_boxes[b] = (rot * lb.box_centre + t, rot.abs() * lb.box_half);
        }
        // Collider centres and frame pairs are placed at most once per check.
        s.next_stamp();
        // Environment first: it is the common cause of an invalid state while planning.
        // Bit g set: group g's box meets the bounding box of the whole scene.
        let mut near_scene = 0u64;
        for (g, members) in cm.group_bounds.iter().enumerate() {
            let (lo, hi) = enclosing_corners(members.iter().map(|&b| s.link_boxes[b as usize]));
            s.group_boxes[g] = (lo, hi);
            near_scene |=
                u64::from(corners_overlap(&lo, &hi, &self.scene_min, &self.scene_max)) << g;
        }
        for (g, oi, members) in &self.env_pairs {
            let (g, oi) = (*g as usize, *oi as usize);
            if near_scene & (1 << g) == 0 {
                continue;
            }
            let o = &self.obstacles[oi];
            let (lo, hi) = &s.group_boxes[g];
            if !corners_overlap(lo, hi, &o.aabb_min, &o.aabb_max) {
                continue;
            }
            for &b in members {
                let b = b as usize;
                let lb = &cm.bounds[b];
                let (oc, oe) = (
                    (o.aabb_min + o.aabb_max) / 2.0,
                    (o.aabb_max - o.aabb_min) / 2.0,
                );
                let (lc, le) = &s.link_boxes[b];
                if !boxes_overlap(lc, le, &oc, &oe)
                    || sphere_box_sq_distance(
                        &(s.rot[lb.frame] * lb.centre + s.frames[lb.frame].translation.vector)
                            .coords,
                        &o.aabb_min,
                        &o.aabb_max,
                    ) > lb.radius * lb.radius
                {
                    continue;
                }
                ensure(cm, s, b);
                for c in lb.colliders.clone() {
                    let col = &cm.colliders[c];
                    let cc = s.collider_centres[c];
                    if !boxes_overlap(&cc.coords, &s.collider_extents[c], &oc, &oe)
                        || sphere_box_sq_distance(&cc.coords, &o.aabb_min, &o.aabb_max)
                            > col.radius * col.radius
                        || sphere_misses(&o.primitive, &o.pose, &cc, col.radius + o.margin)
                    {
                        continue;
                    }
                    let pose = s.frames[col.frame] * col.offset;
                    if intersects(&pose, &col.shape, &o.pose, &o.check_shape) {
                        match f(s, c, oi, true) {
                            Visit::Stop => return,
                            Visit::NextPair => break,
                            Visit::Continue => {}
                        }
                    }
                }
            }
        }
        if !self_pairs {
            return;
        }
        for gp in &cm.group_pairs {
            let ((la, ha), (lb, hb)) =
                (&s.group_boxes[gp.a as usize], &s.group_boxes[gp.b as usize]);
            if !corners_overlap(la, ha, lb, hb) {
                continue;
            }
            for lp in &cm.link_pairs[gp.link_pairs.clone()] {
                let (ia, ib) = (lp.a as usize, lp.b as usize);
                // World-aligned boxes (tighter than spheres for the thin boxes a tight fit is
                // made of), then the pair in the first bound's frame.
                let (ca, ea) = s.link_boxes[ia];
                let (cb, eb) = s.link_boxes[ib];
                if !boxes_overlap(&ca, &ea, &cb, &eb) {
                    continue;
                }
                if let Visit::Stop = visit_bound_pair(cm, s, lp, |sc, i, j| f(sc, i, j, false)) {
                    return;
                }
            }
        }
    }

    /// The smallest distance between any checked pair of bodies at `q` (0 when in collision), and
    /// which pair realises it.
    pub fn distance(&self, q: &[f64]) -> Result<DistanceReport> {
        self.distance_with(q, true)
    }

    /// [`CollisionWorld::distance`] to the obstacles only (the robot's own pairs left out).
    pub fn obstacle_distance(&self, q: &[f64]) -> Result<DistanceReport> {
        self.distance_with(q, false)
    }

    /// Whether every checked pair (obstacles and self) is at least `d` apart at `q`: the
    /// [`CollisionWorld::distance`] query with every pair whose bounding spheres are `d` apart
    /// left out, much cheaper on a robot of many parts.
    /// With a refined level: when either level is (each level's distances are lower bounds of
    /// the robot's).
    pub fn is_clear_by(&self, q: &[f64], d: f64) -> Result<bool> {
        Ok(self.level_is_clear_by(q, d)?
            || match &self.refined {
                Some(w) => w.level_is_clear_by(q, d)?,
                None => false,
            })
    }

    fn level_is_clear_by(&self, q: &[f64], d: f64) -> Result<bool> {
        crate::math::check_finite("d", d)?;
        // parry's closest-points query stops as soon as GJK proves the pair `d` apart; a pair it
        // does not rule out is measured as `distance` measures it (GJK's answer near `d` is
        // approximate, and parry measures two boxes exactly).
        let near = |p1: &Iso, s1: &SharedShape, p2: &Iso, s2: &SharedShape| {
            // Two boxes: measured exactly (parry's box queries can overestimate the gap).
            if s1.as_cuboid().is_some() && s2.as_cuboid().is_some() {
                return shape_distance(p1, s1, p2, s2) < d;
            }
            !matches!(
                parry3d::query::closest_points(
                    &to_parry(p1),
                    s1.as_ref(),
                    &to_parry(p2),
                    s2.as_ref(),
                    d as f32
                ),
                Ok(parry3d::query::ClosestPoints::Disjoint)
            ) && shape_distance(p1, s1, p2, s2) < d
        };
        let clear = self.visit_near_pairs(q, true, d, |pair| {
            if near(pair.pose_a, pair.shape_a, pair.pose_b, pair.shape_b) {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(d)
            }
        })?;
        Ok(clear && self.static_contacts.is_empty())
    }

    /// The larger of the two levels' distances when there is a refined level: both are lower
    /// bounds of the distance between the geometry both levels enclose.
    fn distance_with(&self, q: &[f64], self_pairs: bool) -> Result<DistanceReport> {
        let first = self.level_distance(q, self_pairs)?;
        match &self.refined {
            Some(w) => {
                let second = w.level_distance(q, self_pairs)?;
                Ok(if second.distance > first.distance {
                    second
                } else {
                    first
                })
            }
            None => Ok(first),
        }
    }

    fn level_distance(&self, q: &[f64], self_pairs: bool) -> Result<DistanceReport> {
        let links = self.robot.model().links();
        let mut best = DistanceReport {
            distance: f64::INFINITY,
            a: String::new(),
            b: String::new(),
            environment: false,
        };
        self.visit_near_pairs(q, self_pairs, f64::INFINITY, |pair| {
            let d = shape_distance(pair.pose_a, pair.shape_a, pair.pose_b, pair.shape_b);
            if d < best.distance {
                best = DistanceReport {
                    distance: d.max(0.0),
                    a: links[pair.link_a].name.clone(),
                    b: pair.name_b.to_string(),
                    environment: pair.environment,
                };
            }
            ControlFlow::Continue(best.distance)
        })?;
        Ok(best)
    }

    /// Visits every checked pair at `q` — the robot's primitives against the obstacles, then
    /// (with `self_pairs`) against each other — whose bounding spheres are closer than the bound:
    /// `bound` at first, then whatever the visitor last returned. `false` when the visitor
    /// stopped.
    fn visit_near_pairs(
        &self,
        q: &[f64],
        self_pairs: bool,
        mut bound: f64,
        mut visit: impl FnMut(NearPair<'_>) -> ControlFlow<(), f64>,
    ) -> Result<bool> {
        self.robot.validate("joints", q)?;
        let links = self.robot.model().links();
        let cm = self.robot.collision_model();
        let mut s = self.scratch();
        self.robot.chain().frames_into(q, &mut s.frames);
        let pose = |c: &RobotCollider| s.frames[c.frame] * c.offset;
        let mut step = |pair: NearPair<'_>, bound: &mut f64| match visit(pair) {
            ControlFlow::Continue(b) => {
                *bound = b;
                true
            }
            ControlFlow::Break(()) => false,
        };
        for col in &cm.colliders {
            let p = pose(col);
            for o in &self.obstacles {
                let lower = sphere_box_sq_distance(&p.translation.vector, &o.aabb_min, &o.aabb_max)
                    .sqrt()
                    - col.radius;
                if lower >= bound {
                    continue;
                }
                let pair = NearPair {
                    pose_a: &p,
                    shape_a: &col.shape,
                    link_a: col.link,
                    pose_b: &o.pose,
                    shape_b: &o.shape,
                    name_b: &o.name,
                    environment: true,
                };
                if !step(pair, &mut bound) {
                    return Ok(false);
                }
            }
        }
        for &[i, j] in cm.self_pairs.iter().filter(|_| self_pairs) {
            let (a, b) = (&cm.colliders[i as usize], &cm.colliders[j as usize]);
            let (pa, pb) = (pose(a), pose(b));
            let lower =
                (pa.translation.vector - pb.translation.vector).norm() - a.radius - b.radius;
            if lower >= bound {
                continue;
            }
            let pair = NearPair {
                pose_a: &pa,
                shape_a: &a.shape,
                link_a: a.link,
                pose_b: &pb,
                shape_b: &b.shape,
                name_b: &links[b.link].name,
                environment: false,
            };
            if !step(pair, &mut bound) {
                return Ok(false);
            }
        }
        Ok(true)
    }

    /// Validates the straight joint-space segment from `qa` to `qb` at [`DEFAULT_MOTION_RESOLUTION`].
    pub fn check_motion(&self, qa: &[f64], qb: &[f64]) -> Result<MotionCheck> {
        self.check_motion_with(qa, qb, DEFAULT_MOTION_RESOLUTION)
    }

    /// Validates the straight joint-space segment from `qa` to `qb`, both ends included.
    ///
    /// The segment is cut into `n` equal steps such that no point of any primitive travels more
    /// than `resolution` metres between two consecutive checked states: `n` is
    /// [`motion_bound`] divided by the resolution, rounded up. States are visited
    /// in bisection order (ends, middle, quarters, ...) so that a collision is usually found early.
    pub fn check_motion_with(
        &self,
        qa: &[f64],
        qb: &[f64],
        resolution: f64,
    ) -> Result<MotionCheck> {
        self.robot.validate("from", qa)?;
        self.robot.validate("to", qb)?;
        if !(resolution.is_finite() && resolution > 0.0) {
            return Err(RobotError::NonFinite {
                field: "resolution".into(),
                value: resolution,
            });
        }
        Ok(self.check_motion_unchecked(qa, qb, resolution, &mut self.scratch()))
    }

    /// Number of steps [`CollisionWorld::check_motion_with`] uses for a segment (see
    /// [`motion_steps`]).
    pub fn motion_steps(&self, qa: &[f64], qb: &[f64], resolution: f64) -> usize {
        motion_steps(&self.robot, qa, qb, resolution, &mut Vec::new())
    }

    /// The hot path of [`CollisionWorld::check_motion_with`] (inputs already validated).
    pub fn check_motion_unchecked(
        &self,
        qa: &[f64],
        qb: &[f64],
        resolution: f64,
        s: &mut Scratch,
    ) -> MotionCheck {
        self.motion_unchecked(qa, qb, resolution, s, true)
    }

    /// Like [`CollisionWorld::check_motion_unchecked`], checking the environment only (see
    /// [`CollisionWorld::is_free_of_environment_unchecked`]); the same states.
    ///
    /// # Performance
    /// Self-collision is most of a check in free space: for stored HIRO transits in condition-2
    /// scenes this takes about a fifth of the full check's time (`docs/PERFORMANCE.md`).
    pub fn check_motion_environment_unchecked(
        &self,
        qa: &[f64],
        qb: &[f64],
        resolution: f64,
        s: &mut Scratch,
    ) -> MotionCheck {
        self.motion_unchecked(qa, qb, resolution, s, false)
    }

    fn motion_unchecked(
        &self,
        qa: &[f64],
        qb: &[f64],
        resolution: f64,
        s: &mut Scratch,
        self_pairs: bool,
    ) -> MotionCheck {
        let n = motion_steps(&self.robot, qa, qb, resolution, &mut s.motion_frames);
        let mut q = std::mem::take(&mut s.q);
        q.resize(qa.len(), 0.0);
        let mut result = MotionCheck {
            valid: true,
            states_checked: 0,
            steps: n,
            invalid_at: None,
        };
        let mut test = |i: usize, s: &mut Scratch| -> bool {
            let t = i as f64 / n as f64;
            state_at(qa, qb, i, n, &mut q);
            result.states_checked += 1;
            let free = self.is_free_unchecked(&q, s, self_pairs);
            if !free {
                result.invalid_at = Some(t);
            }
            free
        };
        // Ends first, then the middles of ever smaller intervals (breadth first): every interior
        // state is visited exactly once.
        let mut ok = test(0, s) && test(n, s);
        let mut intervals = std::collections::VecDeque::from([(0usize, n)]);
        while ok {
            let Some((lo, hi)) = intervals.pop_front() else {
                break;
            };
            if hi - lo < 2 {
                continue;
            }
            let mid = lo + (hi - lo) / 2;
            ok = test(mid, s);
            intervals.push_back((lo, mid));
            intervals.push_back((mid, hi));
        }
        s.q = q;
        result.valid = ok;
        if let Some(close) = &self.close
            && ok
            && close.resolution < resolution
        {
            close.check(qa, qb, n, resolution, s, &mut result);
        }
        result
    }
}

impl Close {
    /// The close obstacles' pass of a motion whose `n` steps at `resolution` were free of the
    /// world: each interval between two of those states whose ends are both free of the close
    /// obstacles grown by the world's margin is free of their exact shapes when `resolution` is
    /// at most twice that margin (the world's own proof); every other interval is checked at
    /// [`Close::resolution`] against them grown by the close margin. Adds to `result`.
    fn check(
        &self,
        qa: &[f64],
        qb: &[f64],
        n: usize,
        resolution: f64,
        s: &mut Scratch,
        result: &mut MotionCheck,
    ) {
        let fine_steps = motion_steps(
            &self.fine.robot,
            qa,
            qb,
            self.resolution,
            &mut s.motion_frames,
        );
        let mut q = std::mem::take(&mut s.q);
        q.resize(qa.len(), 0.0);
        let proven = resolution <= 2.0 * self.margin;
        // Whether state `i` is free of the close obstacles grown by the world's margin (only
        // asked when that proves an interval free).
        let coarse_free = |i: usize, s: &mut Scratch, q: &mut [f64]| {
            state_at(qa, qb, i, n, q);
            self.coarse.is_free_unchecked(q, s, false)
        };
        let mut prev = proven && {
            result.states_checked += 1;
            coarse_free(0, s, &mut q)
        };
        // Sub-steps per interval: `n · m` uniform steps are at least `fine_steps`.
        let m = fine_steps.div_ceil(n).max(1);
        'intervals: for i in 0..n {
            let next = proven && {
                result.states_checked += 1;
                coarse_free(i + 1, s, &mut q)
            };
            let free_ends = prev && next;
            prev = next;
            if free_ends {
                continue;
            }
            // State `i · m` is the previous interval's last (or proven free by the margin).
            for k in usize::from(i > 0)..=m {
                state_at(qa, qb, i * m + k, n * m, &mut q);
                result.states_checked += 1;
                if !self.fine.is_free_unchecked(&q, s, false) {
                    result.valid = false;
                    result.invalid_at = Some((i * m + k) as f64 / (n * m) as f64);
                    break 'intervals;
                }
            }
        }
        s.q = q;
    }
}

/// State `i` of `n` uniform steps from `qa` to `qb` into `q` (`qb` exactly at `i == n`).
fn state_at(qa: &[f64], qb: &[f64], i: usize, n: usize, q: &mut [f64]) {
    if i == n {
        q.copy_from_slice(qb);
    } else {
        let t = i as f64 / n as f64;
        for k in 0..qa.len() {
            q[k] = qa[k] + t * (qb[k] - qa[k]);
        }
    }
}

/// The number of uniform steps of the straight joint-space segment from `qa` to `qb` after which
/// no point of any of `robot`'s collision primitives has travelled more than `resolution`:
/// [`motion_bound`] divided by the resolution, rounded up (at least 1). Segments short enough for
/// the configuration-free bound `Σ reach_k · |Δq_k|` to need at most 4 steps use that bound and
/// skip the kinematics. `frames` is a reusable buffer. A property of the robot, not of a scene.
pub fn motion_steps(
    robot: &Robot,
    qa: &[f64],
    qb: &[f64],
    resolution: f64,
    frames: &mut Vec<Iso>,
) -> usize {
    let global = free_bound(robot, qa, qb);
    let bound = if global <= 4.0 * resolution {
        global
    } else {
        tight_bound(robot, qa, qb, global, frames)
    };
    ((bound / resolution).ceil() as usize).max(1)
}

/// The configuration-free bound `Σ reach_k · |Δq_k|`.
fn free_bound(robot: &Robot, qa: &[f64], qb: &[f64]) -> f64 {
    qa.iter()
        .zip(qb)
        .zip(robot.collision_model().reach())
        .map(|((a, b), r)| (b - a).abs() * r)
        .sum()
}

/// An upper bound on how far any point of any of `robot`'s collision primitives travels (path
/// length, metres) per unit of the segment parameter along the straight joint-space segment from
/// `qa` to `qb`, at its fastest: `n` uniform steps move no point more than this bound divided by
/// `n`.
///
/// Joint `k` turning by `Δq_k` moves a point at distance `r` from its axis by `r · |Δq_k|`.
/// The distance of a carried point from axis `k` changes only through the joints after `k`,
/// by at most `G_k = Σ_{j > k} reach_j · |Δq_j|` over a piece of the segment (linearly in the
/// segment parameter), so along the piece it stays below `(r_k(a) + r_k(b) + G_k) / 2`, where
/// `r_k(q)` is the largest distance from axis `k` of a link bounding sphere it carries at `q`
/// and `a`, `b` are the piece's ends. The segment is cut into pieces of at most
/// [`MOTION_BOUND_PIECE`] radians in every joint; each piece's bound is the smaller of that sum
/// and the configuration-free `Σ reach_k · |Δq_k|`, and the segment's is the largest piece's
/// (times the number of pieces). Prismatic joints move points by `|Δq_k|`.
///
/// # Performance
/// One group forward kinematics and one pass over the link bounding spheres per piece end,
/// about as much as one validity check.
pub fn motion_bound(robot: &Robot, qa: &[f64], qb: &[f64], frames: &mut Vec<Iso>) -> f64 {
    tight_bound(robot, qa, qb, free_bound(robot, qa, qb), frames)
}

fn tight_bound(robot: &Robot, qa: &[f64], qb: &[f64], global: f64, fa: &mut Vec<Iso>) -> f64 {
    let cm = robot.collision_model();
    let chain = robot.chain();
    let reach = cm.reach();
    let n = qa.len();
    let dq: Vec<f64> = (0..n).map(|k| (qb[k] - qa[k]).abs()).collect();
    let widest = dq.iter().cloned().fold(0.0, f64::max);
    if widest == 0.0 {
        return global;
    }
    fa.resize(chain.frame_count(), Iso::identity());
    let pieces = (widest / MOTION_BOUND_PIECE).ceil().max(1.0) as usize;
    let growth: Vec<f64> = (0..n)
        .map(|k| {
            (k + 1..n)
                .filter(|&j| chain.frame_is_ancestor(k + 1, j + 1))
                .map(|j| dq[j] * reach[j])
                .sum::<f64>()
                / pieces as f64
        })
        .collect();
    let farthest = |frames: &[Iso], out: &mut [f64]| {
        for (k, r) in out.iter_mut().enumerate() {
            let jf = k + 1;
            let o = frames[jf].translation.vector;
            let u = frames[jf].rotation * chain.axis(k).into_inner();
            *r = cm
                .bounds
                .iter()
                .filter(|lb| chain.frame_is_ancestor(jf, lb.frame))
                .map(|lb| {
                    let c = (frames[lb.frame] * lb.centre).coords - o;
                    (c - u * c.dot(&u)).norm() + lb.radius
                })
                .fold(0.0, f64::max);
        }
    };
    let mut q = qa.to_vec();
    chain.frames_into(&q, fa);
    let mut r_prev = vec![0.0; n];
    let mut r_next = vec![0.0; n];
    farthest(fa, &mut r_prev);
    let mut worst = 0.0f64;
    for i in 1..=pieces {
        let t = i as f64 / pieces as f64;
        for k in 0..n {
            q[k] = qa[k] + t * (qb[k] - qa[k]);
        }
        chain.frames_into(&q, fa);
        farthest(fa, &mut r_next);
        let mut b = 0.0;
        for k in 0..n {
            let d = dq[k] / pieces as f64;
            if d == 0.0 {
                continue;
            }
            b += if chain.is_prismatic(k) {
                d
            } else {
                d * (0.5 * (r_prev[k] + r_next[k] + growth[k])).min(reach[k])
            };
        }
        worst = worst.max(b);
        std::mem::swap(&mut r_prev, &mut r_next);
    }
    (worst * pieces as f64).min(global)
}

/// Whether link bound `lb` can meet obstacle `o` in any configuration. Exact pruning only for links
/// on frame 1 when frame 1 hangs off the root through one revolute joint (HIRO's waist): such a
/// link's sphere sweeps a ring about the joint axis, which cannot meet a box lying wholly outside
/// the ring's height band or radius. Every other pair is kept.
fn env_pair_possible(chain: &GroupChain, lb: &LinkBound, o: &PreparedObstacle) -> bool {
    if lb.frame != 1 || chain.parent_of_frame(1) != 0 || chain.is_prismatic(0) {
        return true;
    }
    let joint = chain.joint_offset(0);
    let (origin, axis) = (
        joint.translation.vector,
        joint.rotation * chain.axis(0).into_inner(),
    );
    // Frame 1 at zero motion is the joint frame itself, so the link centre at q0 = 0 is:
    let c = joint * lb.centre;
    let rel = c.coords - origin;
    let h = rel.dot(&axis);
    let rho = (rel - axis * h).norm();
    let (mut hmin, mut hmax, mut rmax) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for i in 0..8 {
        let corner = Vector3::new(
            if i & 1 == 0 {
                o.aabb_min.x
            } else {
                o.aabb_max.x
            },
            if i & 2 == 0 {
                o.aabb_min.y
            } else {
                o.aabb_max.y
            },
            if i & 4 == 0 {
                o.aabb_min.z
            } else {
                o.aabb_max.z
            },
        ) - origin;
        let hc = corner.dot(&axis);
        hmin = hmin.min(hc);
        hmax = hmax.max(hc);
        rmax = rmax.max((corner - axis * hc).norm());
    }
    let r = lb.radius;
    !(h + r < hmin || h - r > hmax || rho - r > rmax)
}

/// Whether a sphere (world centre, radius) certainly misses primitive `p` whose parry shape sits
/// at `pose` (parry's frame: a cylinder runs along +y there). Exact for every primitive kind.
#[inline]
fn sphere_misses(p: &Primitive, pose: &Iso, centre: &Point3<f64>, radius: f64) -> bool {
    sphere_misses_local(p, &pose.inverse_transform_point(centre).coords, radius)
}

/// [`sphere_misses`] with the sphere's centre already in the primitive's (parry) frame.
#[inline]
fn sphere_misses_local(p: &Primitive, l: &Vector3<f64>, radius: f64) -> bool {
    let d2 = match *p {
        Primitive::Box { size } => {
            let half = Vector3::new(0.5 * size[0], 0.5 * size[1], 0.5 * size[2]);
            sphere_box_sq_distance(l, &-half, &half)
        }
        Primitive::Sphere { radius: r } => (l.norm() - r).max(0.0).powi(2),
        Primitive::Cylinder { radius: r, length } => {
            let dr = (l.x.hypot(l.z) - r).max(0.0);
            let dy = (l.y.abs() - 0.5 * length).max(0.0);
            dr * dr + dy * dy
        }
        Primitive::Capsule { radius: r, length } => {
            let z = l.z.clamp(-0.5 * length, 0.5 * length);
            ((l - Vector3::new(0.0, 0.0, z)).norm() - r)
                .max(0.0)
                .powi(2)
        }
    };
    d2 > radius * radius
}

/// One bit per collider of bound `own` whose box (aligned with the bound's frame) meets the box
/// `(c, e)` given in that frame.
// Out of line, as `visit_bound_pair` and `boxes_touch`: as fast as inlined in alternating
// criterion runs, 160 fewer instructions a check, and profiles show each one's cost.
#[inline(never)]
fn frame_mask(
    cm: &CollisionModel,
    own: &LinkBound,
    c: &Vector3<f64>,
    e: &Vector3<f64>,
) -> ColliderMask {
    let r = own.colliders.clone();
    let mut mask: ColliderMask = 0;
    for (k, (t, h)) in cm.col_t[r.clone()].iter().zip(&cm.col_e[r]).enumerate() {
        mask |= ColliderMask::from(boxes_overlap(t, h, c, e)) << k;
    }
    mask
}

/// Tests link bounds `lp.a < lp.b` of `cm` (on different frames, at the frames in `s`) pair by
/// pair, and calls `f` with each enabled collider pair that touches; returns what `f` last
/// said (`Continue` when nothing touched or `f` asked to go on).
///
/// Everything is done in the first bound's frame, where its boxes need no placing: each bound's
/// box turned into the other's frame (the six face axes of a separating-axis test of the two),
/// each bound's colliders that reach the other bound's box (boxes in their own frame), the
/// second bound's near colliders turned into the first's frame and their boxes tested, then the
/// exact sphere rejections (one primitive misses the other's bounding sphere) and the exact test
/// ([`boxes_touch`] for two boxes, parry at the world poses for other pairs).
#[inline(never)]
fn visit_bound_pair(
    cm: &CollisionModel,
    s: &mut Scratch,
    lp: &LinkPair,
    mut f: impl FnMut(&Scratch, usize, usize) -> Visit,
) -> Visit {
    let (ba, bb) = (&cm.bounds[lp.a as usize], &cm.bounds[lp.b as usize]);
    let rel = s.rel(ba.frame, bb.frame);
    let (cb, eb) = rel.box_in_a(&bb.box_centre, &bb.box_half);
    if !boxes_overlap(&ba.box_centre, &ba.box_half, &cb, &eb) {
        return Visit::Continue;
    }
    let (ca, ea) = rel.box_in_b(&ba.box_centre, &ba.box_half);
    if !boxes_overlap(&bb.box_centre, &bb.box_half, &ca, &ea) {
        return Visit::Continue;
    }
    let ma = frame_mask(cm, ba, &cb, &eb);
    if ma == 0 {
        return Visit::Continue;
    }
    let mb = frame_mask(cm, bb, &ca, &ea);
    if mb == 0 {
        return Visit::Continue;
    }
    let mut m = mb;
    while m != 0 {
        let k = m.trailing_zeros() as usize;
        m &= m - 1;
        let j = bb.colliders.start + k;
        s.pair[k] = rel.box_in_a(&cm.col_t[j], &cm.col_e[j]);
    }
    let mut rows = ma;
    while rows != 0 {
        let ka = rows.trailing_zeros() as usize;
        rows &= rows - 1;
        let mut cols = lp.enabled[ka] & mb;
        let i = ba.colliders.start + ka;
        let (ti, ei) = (&cm.col_t[i], &cm.col_e[i]);
        let mut i_in_b = None;
        while cols != 0 {
            let kb = cols.trailing_zeros() as usize;
            cols &= cols - 1;
            let (cj, ej) = &s.pair[kb];
            if !boxes_overlap(ti, ei, cj, ej) {
                continue;
            }
            let j = bb.colliders.start + kb;
            let (a, b) = (&cm.colliders[i], &cm.colliders[j]);
            let j_in_a = a.offset.inverse_transform_point(&Point3::from(*cj));
            if sphere_misses_local(&a.primitive, &j_in_a.coords, b.radius) {
                continue;
            }
            let i_in_b = *i_in_b.get_or_insert_with(|| rel.r.tr_mul(&(ti - rel.t)));
            let i_in_b = b.offset.inverse_transform_point(&Point3::from(i_in_b));
            if sphere_misses_local(&b.primitive, &i_in_b.coords, a.radius) {
                continue;
            }
            let touching = match (&cm.col_box[i], &cm.col_box[j]) {
                (Some((ha, ra)), Some((hb, rb))) => {
                    boxes_touch(ha, hb, &ra.tr_mul(&(rel.r * rb)), &j_in_a.coords)
                }
                _ => {
                    let pa = s.frames[a.frame] * a.offset;
                    let pb = s.frames[b.frame] * b.offset;
                    intersects(&pa, &a.shape, &pb, &b.shape)
                }
            };
            if touching {
                match f(s, i, j) {
                    Visit::Continue => {}
                    v => return v,
                }
            }
        }
    }
    Visit::Continue
}

/// A box collider's half-extents, as its parry shape holds them, and its rotation in its frame.
fn box_of(c: &RobotCollider) -> Option<(Vector3<f64>, nalgebra::Matrix3<f64>)> {
    c.shape.as_cuboid().map(|b| {
        (
            b.half_extents.map(f64::from),
            c.offset.rotation.to_rotation_matrix().into_inner(),
        )
    })
}

/// Whether two boxes touch (touching counts): half-extents `ha` at the origin along the axes,
/// and `hb` turned by `r` about its centre `t` (separating-axis test of the 15 axes, Ericson,
/// Real-Time Collision Detection, 4.4.1; in f64, where parry's runs in f32). Edge pairs that
/// are parallel within 1e-12 get a little of `|r|` added, so that they never separate boxes
/// that touch.
#[inline(never)]
fn boxes_touch(
    ha: &Vector3<f64>,
    hb: &Vector3<f64>,
    r: &nalgebra::Matrix3<f64>,
    t: &Vector3<f64>,
) -> bool {
    let ar = r.abs().add_scalar(1e-12);
    let (a, b) = (ha, hb);
    for i in 0..3 {
        if t[i].abs() > a[i] + b[0] * ar[(i, 0)] + b[1] * ar[(i, 1)] + b[2] * ar[(i, 2)] {
            return false;
        }
    }
    for j in 0..3 {
        let ra = a[0] * ar[(0, j)] + a[1] * ar[(1, j)] + a[2] * ar[(2, j)];
        let d = t[0] * r[(0, j)] + t[1] * r[(1, j)] + t[2] * r[(2, j)];
        if d.abs() > ra + b[j] {
            return false;
        }
    }
    // The cross products of A's axis i with B's axis j.
    for i in 0..3 {
        let (i1, i2) = ((i + 1) % 3, (i + 2) % 3);
        for j in 0..3 {
            let (j1, j2) = ((j + 1) % 3, (j + 2) % 3);
            let ra = a[i1] * ar[(i2, j)] + a[i2] * ar[(i1, j)];
            let rb = b[j1] * ar[(i, j2)] + b[j2] * ar[(i, j1)];
            let d = t[i2] * r[(i1, j)] - t[i1] * r[(i2, j)];
            if d.abs() > ra + rb {
                return false;
            }
        }
    }
    true
}

fn ensure(cm: &CollisionModel, s: &mut Scratch, b: usize) {
    if s.link_stamp[b] != s.stamp {
        s.link_stamp[b] = s.stamp;
        let lb = &cm.bounds[b];
        let (rot, t) = (s.rot[lb.frame], s.frames[lb.frame].translation.vector);
        let abs = rot.abs();
        for c in lb.colliders.clone() {
            s.collider_centres[c] = Point3::from(rot * cm.col_t[c] + t);
            s.collider_extents[c] = abs * cm.col_e[c];
        }
    }
}

/// The half-extents, in the collider's frame, of the box aligned with that frame that encloses
/// it with [`BOX_SLACK`] to spare (centred on `offset.translation`: every primitive is centred on its origin). In the parry
/// frame `offset` leads to, a box is along its axes, a cylinder runs along +y and a capsule along
/// +z (see [`parry_shape`]); a convex mesh part stands as its bounding sphere.
fn frame_half_extents(c: &RobotCollider) -> Vector3<f64> {
    let h = match c.primitive {
        Primitive::Box { size } => Vector3::from(size) / 2.0,
        Primitive::Sphere { radius } => Vector3::repeat(radius),
        Primitive::Cylinder { radius, length } => Vector3::new(radius, length / 2.0, radius),
        Primitive::Capsule { radius, length } => {
            Vector3::new(radius, radius, length / 2.0 + radius)
        }
    };
    c.offset.rotation.to_rotation_matrix().matrix().abs() * h.add_scalar(BOX_SLACK)
}

/// Slack of every collider's box, each way: parry's exact tests run in single precision, so
/// boxes a hair apart in double precision may hold primitives parry calls touching. (Added to
/// the half-extents in the collider's frame, it grows the world box by at least as much: each
/// row of a rotation's absolute matrix sums to at least 1.)
const BOX_SLACK: f64 = 1e-6;

/// Whether two world-aligned boxes (centre, half-extents) overlap (touching counts), without
/// branches.
#[inline(always)]
fn boxes_overlap(
    ca: &Vector3<f64>,
    ea: &Vector3<f64>,
    cb: &Vector3<f64>,
    eb: &Vector3<f64>,
) -> bool {
    ((ca.x - cb.x).abs() <= ea.x + eb.x)
        & ((ca.y - cb.y).abs() <= ea.y + eb.y)
        & ((ca.z - cb.z).abs() <= ea.z + eb.z)
}

/// Whether two world-aligned boxes given by their corners (min, max) overlap (touching
/// counts), without branches.
#[inline(always)]
fn corners_overlap(
    la: &Vector3<f64>,
    ha: &Vector3<f64>,
    lb: &Vector3<f64>,
    hb: &Vector3<f64>,
) -> bool {
    (la.x <= hb.x)
        & (lb.x <= ha.x)
        & (la.y <= hb.y)
        & (lb.y <= ha.y)
        & (la.z <= hb.z)
        & (lb.z <= ha.z)
}

#[inline]
fn sphere_box_sq_distance(c: &Vector3<f64>, min: &Vector3<f64>, max: &Vector3<f64>) -> f64 {
    // Per axis the distance outside the slab (at most one of the two is positive), without
    // branches: their outcome is hard to predict, and a missed one costs more than the
    // arithmetic.
    (min - c)
        .sup(&(c - max))
        .sup(&Vector3::zeros())
        .norm_squared()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// A primitive of kind `k % 4` (box, sphere, cylinder, capsule) of random size.
    fn random_primitive(k: usize, rng: &mut ChaCha8Rng) -> Primitive {
        match k % 4 {
            0 => Primitive::Box {
                size: [0, 1, 2].map(|_| rng.random_range(0.001..0.3)),
            },
            1 => Primitive::Sphere {
                radius: rng.random_range(0.001..0.2),
            },
            2 => Primitive::Cylinder {
                radius: rng.random_range(0.001..0.2),
                length: rng.random_range(0.001..0.4),
            },
            _ => Primitive::Capsule {
                radius: rng.random_range(0.001..0.2),
                length: rng.random_range(0.0..0.4),
            },
        }
    }

    /// Two boxes of random half-extents (3–50 mm) at random poses within `spread` of the origin.
    fn random_box_pair(
        rng: &mut ChaCha8Rng,
        spread: f64,
    ) -> (Vector3<f64>, Vector3<f64>, Iso, Iso) {
        let half = |rng: &mut ChaCha8Rng| Vector3::from_fn(|_, _| rng.random_range(0.003..0.05));
        let pose = |rng: &mut ChaCha8Rng| {
            Iso::from_parts(
                nalgebra::Translation3::from(Vector3::from_fn(|_, _| {
                    rng.random_range(-spread..spread)
                })),
                nalgebra::UnitQuaternion::from_scaled_axis(Vector3::from_fn(|_, _| {
                    rng.random_range(-3.0..3.0)
                })),
            )
        };
        (half(rng), half(rng), pose(rng), pose(rng))
    }

    /// Two boxes: `shape_distance` agrees with the smallest distance from points on one box's
    /// surface to the other (a dense grid: an upper bound within half a grid cell), where
    /// parry's `query::distance` overestimates in some poses (dimforge/parry#431).
    #[test]
    fn box_distances_are_the_gap_between_the_boxes() {
        let mut rng = ChaCha8Rng::seed_from_u64(431);
        let (mut worst_theirs, mut worst_gjk) = (0.0f64, 0.0f64);
        for _ in 0..300 {
            let (h1, h2, p1, p2) = random_box_pair(&mut rng, 0.08);
            // Half-extents exactly representable in f32, as the shapes hold them.
            let (h1, h2) = (
                h1.map(|v| f64::from(v as f32)),
                h2.map(|v| f64::from(v as f32)),
            );
            let s1 = SharedShape::cuboid(h1.x as f32, h1.y as f32, h1.z as f32);
            let s2 = SharedShape::cuboid(h2.x as f32, h2.y as f32, h2.z as f32);
            let ours = shape_distance(&p1, &s1, &p2, &s2);
            if ours == 0.0 {
                // Touching: the exact separating-axis test agrees.
                assert!(boxes_intersect_exact(&p1, &h1, &p2, &h2));
                continue;
            }
            // Points on box 1's surface, distances to box 2.
            let n = 24;
            let mut brute = f64::INFINITY;
            for i in 0..=n {
                for j in 0..=n {
                    for f in 0..6 {
                        let (u, v) = (
                            2.0 * i as f64 / n as f64 - 1.0,
                            2.0 * j as f64 / n as f64 - 1.0,
                        );
                        let l = match f {
                            0 => [1.0, u, v],
                            1 => [-1.0, u, v],
                            2 => [u, 1.0, v],
                            3 => [u, -1.0, v],
                            4 => [u, v, 1.0],
                            _ => [u, v, -1.0],
                        };
                        let p = p1 * nalgebra::Point3::new(l[0] * h1.x, l[1] * h1.y, l[2] * h1.z);
                        // Exact point-to-box distance in f64.
                        let q = p2.inverse_transform_point(&p).coords;
                        let c = Vector3::from_fn(|i, _| q[i].clamp(-h2[i], h2[i]));
                        brute = brute.min((q - c).norm());
                    }
                }
            }
            // The grid's points are at most one cell's diagonal from the true closest point.
            let cell = 2.0 * h1.max() / n as f64 * 2f64.sqrt();
            let theirs = f64::from(
                parry3d::query::distance(&to_parry(&p1), s1.as_ref(), &to_parry(&p2), s2.as_ref())
                    .unwrap(),
            );
            let pos12 = to_parry(&p1).inv_mul(&to_parry(&p2));
            let gjk = f64::from(parry3d::query::details::distance_support_map_support_map(
                &pos12,
                s1.as_cuboid().unwrap(),
                s2.as_cuboid().unwrap(),
            ));
            assert!(ours <= brute + 1e-9, "{ours} above the sampled {brute}");
            assert!(
                ours >= brute - cell - 1e-9,
                "{ours} below the sampled {brute}"
            );
            worst_theirs = worst_theirs.max(theirs - brute);
            worst_gjk = worst_gjk.max(gjk - brute);
        }
        // What parry gives on the same pairs (the reason for `box_distance`).
        println!(
            "parry on 300 box pairs, most above the sampled gap: query::distance {:.2} mm, GJK \
             {:.2} mm",
            worst_theirs * 1e3,
            worst_gjk * 1e3
        );
    }

    /// Whether two boxes overlap, by the separating-axis theorem in f64 (15 axes).
    fn boxes_intersect_exact(p1: &Iso, h1: &Vector3<f64>, p2: &Iso, h2: &Vector3<f64>) -> bool {
        let a = p1.rotation.to_rotation_matrix();
        let b = p2.rotation.to_rotation_matrix();
        let (a, b) = (a.matrix(), b.matrix());
        let d = p2.translation.vector - p1.translation.vector;
        let mut axes: Vec<Vector3<f64>> = Vec::new();
        for i in 0..3 {
            axes.push(a.column(i).into());
            axes.push(b.column(i).into());
            for j in 0..3 {
                let c: Vector3<f64> = a.column(i).cross(&b.column(j));
                if c.norm() > 1e-9 {
                    axes.push(c.normalize());
                }
            }
        }
        axes.iter().all(|ax| {
            let r1: f64 = (0..3).map(|i| h1[i] * a.column(i).dot(ax).abs()).sum();
            let r2: f64 = (0..3).map(|i| h2[i] * b.column(i).dot(ax).abs()).sum();
            d.dot(ax).abs() <= r1 + r2
        })
    }

    /// parry's box-box intersection test (the hot path) against an exact separating-axis test:
    /// no pair the exact test calls overlapping by more than a micrometre is called apart.
    #[test]
    fn box_intersection_tests_agree_with_the_separating_axis_theorem() {
        let mut rng = ChaCha8Rng::seed_from_u64(436);
        let (mut missed, mut near) = (0, 0);
        for _ in 0..20_000 {
            let (h1, h2, p1, p2) = random_box_pair(&mut rng, 0.06);
            let s1 = SharedShape::cuboid(h1.x as f32, h1.y as f32, h1.z as f32);
            let s2 = SharedShape::cuboid(h2.x as f32, h2.y as f32, h2.z as f32);
            // Overlapping even with each box shrunk by 1 µm: parry must say so.
            let shrink = Vector3::repeat(1e-6);
            if boxes_intersect_exact(&p1, &(h1 - shrink), &p2, &(h2 - shrink)) {
                near += 1;
                if !intersects(&p1, &s1, &p2, &s2) {
                    missed += 1;
                }
            }
        }
        assert!(near > 1000, "{near}");
        assert_eq!(missed, 0, "of {near} overlapping pairs");
    }

    /// The checker's own box–box test: the same answer as the reference separating-axis test
    /// above, and as parry wherever the boxes overlap or stand apart by more than a micrometre.
    #[test]
    fn the_box_test_agrees_with_the_separating_axis_theorem_and_parry() {
        let mut rng = ChaCha8Rng::seed_from_u64(437);
        let (mut touching, mut apart) = (0, 0);
        for k in 0..20_000 {
            let (h1, h2, p1, mut p2) = random_box_pair(&mut rng, 0.06);
            if k % 4 == 0 {
                // Parallel faces and edges, the degenerate axes.
                p2.rotation = p1.rotation;
            }
            let (h1, h2) = (
                h1.map(|v| f64::from(v as f32)),
                h2.map(|v| f64::from(v as f32)),
            );
            let r = (p1.rotation.inverse() * p2.rotation).to_rotation_matrix();
            let t = p1.inverse_transform_point(&Point3::from(p2.translation.vector));
            let ours = boxes_touch(&h1, &h2, r.matrix(), &t.coords);
            assert_eq!(
                ours,
                boxes_intersect_exact(&p1, &h1, &p2, &h2),
                "{h1} {h2} {p1} {p2}"
            );
            let s1 = SharedShape::cuboid(h1.x as f32, h1.y as f32, h1.z as f32);
            let s2 = SharedShape::cuboid(h2.x as f32, h2.y as f32, h2.z as f32);
            let grow = Vector3::repeat(1e-6);
            let clear = !boxes_intersect_exact(&p1, &(h1 + grow), &p2, &(h2 + grow));
            let deep = boxes_intersect_exact(&p1, &(h1 - grow), &p2, &(h2 - grow));
            if clear || deep {
                assert_eq!(ours, intersects(&p1, &s1, &p2, &s2), "{h1} {h2} {p1} {p2}");
            }
            if ours {
                touching += 1;
            } else {
                apart += 1;
            }
        }
        assert!(touching > 2_000 && apart > 2_000, "{touching} {apart}");
    }

    /// The shipped HIRO.
    fn hiro() -> Arc<Robot> {
        let assets = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets"));
        Arc::new(Robot::hiro(assets).unwrap())
    }

    #[test]
    fn sphere_misses_never_rejects_a_touching_sphere() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut rejected = 0;
        for _ in 0..20_000 {
            let k = rng.random_range(0..4);
            let prim = random_primitive(k, &mut rng);
            let (shape, corr) = parry_shape(&prim);
            let pose = crate::math::iso_from_xyz_rpy(
                [
                    rng.random_range(-0.1..0.1),
                    rng.random_range(-0.1..0.1),
                    rng.random_range(-0.1..0.1),
                ],
                [
                    rng.random_range(-3.0..3.0),
                    rng.random_range(-3.0..3.0),
                    rng.random_range(-3.0..3.0),
                ],
            ) * corr;
            let centre = Point3::new(
                rng.random_range(-0.3..0.3),
                rng.random_range(-0.3..0.3),
                rng.random_range(-0.3..0.3),
            );
            let radius = rng.random_range(0.005..0.1);
            if sphere_misses(&prim, &pose, &centre, radius) {
                rejected += 1;
                let ball = SharedShape::ball(radius as f32 * 0.999);
                let at = Iso::translation(centre.x, centre.y, centre.z);
                assert!(
                    !intersects(&pose, &shape, &at, &ball),
                    "{prim:?} rejected a touching sphere"
                );
            }
        }
        assert!(
            rejected > 5_000,
            "the test must exercise rejections ({rejected})"
        );
    }

    #[test]
    fn frame_boxes_enclose_every_primitive_kind_in_any_pose() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        for k in 0..4_000 {
            let primitive = random_primitive(k, &mut rng);
            let (shape, correction) = parry_shape(&primitive);
            let origin = Iso::from_parts(
                nalgebra::Translation3::new(
                    rng.random_range(-0.5..0.5),
                    rng.random_range(-0.5..0.5),
                    rng.random_range(-0.5..0.5),
                ),
                nalgebra::UnitQuaternion::from_euler_angles(
                    rng.random_range(-3.2..3.2),
                    rng.random_range(-3.2..3.2),
                    rng.random_range(-3.2..3.2),
                ),
            );
            let c = RobotCollider {
                link: 0,
                part: None,
                frame: 0,
                offset: origin * correction,
                primitive,
                radius: primitive.bounding_radius(),
                shape,
            };
            let (centre, half) = (c.offset.translation.vector, frame_half_extents(&c));
            let aabb = c.shape.compute_aabb(&to_parry(&c.offset));
            for i in 0..3 {
                let (lo, hi) = (f64::from(aabb.mins[i]), f64::from(aabb.maxs[i]));
                // parry's single-precision box against ours: 1 µm for its rounding.
                assert!(
                    centre[i] - half[i] <= lo + 1e-6 && hi - 1e-6 <= centre[i] + half[i],
                    "{primitive:?} axis {i}: [{lo}, {hi}] not in our box"
                );
            }
        }
    }

    /// The benchmark's table and five tabletop objects (as `benches/common`).
    fn tabletop() -> Environment {
        use crate::environment::{Obstacle, SolidPrimitive};
        use crate::math::Pose;
        let o = |name: &str, shape: SolidPrimitive, p: [f64; 3]| Obstacle {
            name: name.into(),
            shape,
            pose: Pose {
                position: p,
                orientation: [0.0, 0.0, 0.0, 1.0],
            },
        };
        Environment {
            obstacles: vec![
                o(
                    "table",
                    SolidPrimitive::cuboid(0.6, 1.2, 0.03),
                    [0.45, 0.0, -0.115],
                ),
                o(
                    "bottle",
                    SolidPrimitive::cylinder(0.22, 0.035),
                    [0.45, 0.25, 0.01],
                ),
                o(
                    "bowl",
                    SolidPrimitive::cylinder(0.07, 0.075),
                    [0.55, -0.05, -0.065],
                ),
                o(
                    "beaker",
                    SolidPrimitive::cylinder(0.12, 0.04),
                    [0.35, -0.2, -0.04],
                ),
                o(
                    "dish",
                    SolidPrimitive::cylinder(0.025, 0.1),
                    [0.6, 0.35, -0.0875],
                ),
                o(
                    "mug",
                    SolidPrimitive::cylinder(0.09, 0.03),
                    [0.4, 0.1, -0.055],
                ),
            ],
        }
    }

    /// Every (link, other link or `usize::MAX - obstacle`) with a touching primitive pair on
    /// level `w` at frames `f`, by testing every enabled pair exactly (after the exact test of
    /// the two primitives' bounding spheres): no broad phase of the checker's. Pairs of boxes
    /// with [`boxes_touch`] at their world poses, other pairs with parry, as the checker does.
    fn touching_links(w: &CollisionWorld, f: &[Iso]) -> Vec<(usize, usize)> {
        let cm = w.robot.collision_model();
        let pose = |c: &RobotCollider| f[c.frame] * c.offset;
        let centre: Vec<Vector3<f64>> = cm
            .colliders
            .iter()
            .map(|c| pose(c).translation.vector)
            .collect();
        let mut out = Vec::new();
        for (c, col) in cm.colliders.iter().enumerate() {
            if cm.fixed.contains(&(c as u32)) {
                continue;
            }
            for (oi, o) in w.obstacles.iter().enumerate() {
                if intersects(&pose(col), &col.shape, &o.pose, &o.check_shape) {
                    out.push((col.link, usize::MAX - oi));
                }
            }
        }
        for &[i, j] in &cm.self_pairs {
            let (i, j) = (i as usize, j as usize);
            let (a, b) = (&cm.colliders[i], &cm.colliders[j]);
            let r = a.radius + b.radius;
            let exact = || match (&cm.col_box[i], &cm.col_box[j]) {
                (Some((ha, _)), Some((hb, _))) => {
                    let (pa, pb) = (pose(a), pose(b));
                    let r = (pa.rotation.inverse() * pb.rotation).to_rotation_matrix();
                    let t = pa.inverse_transform_point(&Point3::from(pb.translation.vector));
                    boxes_touch(ha, hb, r.matrix(), &t.coords)
                }
                _ => intersects(&pose(a), &a.shape, &pose(b), &b.shape),
            };
            if (centre[i] - centre[j]).norm_squared() <= r * r && exact() {
                out.push((a.link.min(b.link), a.link.max(b.link)));
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    /// The validity check against its definition, pair by pair: a state is free unless some
    /// link pair (or link and obstacle) touches on the first level and on the refined level.
    /// Random configurations and ones near the boundary (small steps from free states), in the
    /// benchmark's tabletop scene, with and without self pairs.
    #[test]
    fn the_check_answers_what_testing_every_pair_answers() {
        let robot = hiro();
        let world = CollisionWorld::new(robot.clone(), &tabletop()).unwrap();
        let fine = world
            .refined
            .as_deref()
            .expect("the shipped HIRO has a refined level");
        let mut s = world.scratch();
        let mut rng = ChaCha8Rng::seed_from_u64(14);
        let mut frames = vec![Iso::identity(); robot.chain().frame_count()];
        let (mut free, mut cleared, mut blocked, mut self_only) = (0, 0, 0, 0);
        let mut last_free = robot.named_pose("init").unwrap().to_vec();
        for k in 0..1_500 {
            let q = if k % 2 == 0 {
                robot.random_configuration(&mut rng)
            } else {
                let mut q = last_free.clone();
                for (v, l) in q.iter_mut().zip(&robot.group().limits) {
                    *v = (*v + rng.random_range(-0.15..0.15)).clamp(l.lower, l.upper);
                }
                q
            };
            robot.chain().frames_into(&q, &mut frames);
            let (all_first, all_second) = (
                touching_links(&world, &frames),
                touching_links(fine, &frames),
            );
            let mut answers = [true; 2];
            for self_pairs in [true, false] {
                let keep = |v: &[(usize, usize)]| -> Vec<(usize, usize)> {
                    v.iter()
                        .copied()
                        .filter(|p| self_pairs || p.1 > usize::MAX / 2)
                        .collect()
                };
                let (first, second) = (keep(&all_first), keep(&all_second));
                let expected = !first.iter().any(|p| second.contains(p));
                answers[usize::from(!self_pairs)] = expected;
                assert_eq!(
                    world.is_free_unchecked(&q, &mut s, self_pairs),
                    expected,
                    "q = {q:?}, self pairs {self_pairs}: first level {first:?}, refined {second:?}"
                );
                if self_pairs {
                    if expected {
                        free += 1;
                        last_free = q.clone();
                        cleared += usize::from(!first.is_empty());
                    } else {
                        blocked += 1;
                    }
                }
            }
            self_only += usize::from(!answers[0] && answers[1]);
        }
        eprintln!(
            "free {free}, blocked {blocked} ({self_only} by self-collision alone), cleared by the \
             refined level {cleared}"
        );
        // Both answers, states blocked by self-collision alone and states only the refined
        // level clears must be exercised.
        assert!(
            free > 600 && blocked > 150 && self_only > 100 && cleared > 50,
            "{free} {blocked} {self_only} {cleared}"
        );
    }

    #[test]
    fn the_broad_phase_boxes_enclose_every_primitive_and_link() {
        let robot = hiro();
        let world = CollisionWorld::new(robot.clone(), &Environment::default()).unwrap();
        let cm = robot.collision_model();
        let mut s = world.scratch();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..50 {
            let q = robot.random_configuration(&mut rng);
            world.is_valid_unchecked(&q, &mut s);
            // Every link's collider boxes (a check places only the ones it needs).
            s.stamp = s.stamp.wrapping_add(1);
            for (b, lb) in cm.bounds.iter().enumerate() {
                ensure(cm, &mut s, b);
                let (lc, le) = s.link_boxes[b];
                for c in lb.colliders.clone() {
                    let col = &cm.colliders[c];
                    let pose = to_parry(&(s.frames[col.frame] * col.offset));
                    let aabb = col.shape.compute_aabb(&pose);
                    let (cc, ce) = (s.collider_centres[c].coords, s.collider_extents[c]);
                    for k in 0..3 {
                        let (lo, hi) = (f64::from(aabb.mins[k]), f64::from(aabb.maxs[k]));
                        // parry's f32 box against ours, 1 µm for the rounding.
                        assert!(cc[k] - ce[k] <= lo + 1e-6 && hi - 1e-6 <= cc[k] + ce[k]);
                        assert!(lc[k] - le[k] <= lo + 1e-6 && hi - 1e-6 <= lc[k] + le[k]);
                    }
                }
            }
        }
    }

    #[test]
    fn waist_ring_pruning_keeps_every_pair_that_can_touch() {
        let robot = hiro();
        let cm = robot.collision_model();
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let mut pruned = 0;
        for _ in 0..200 {
            let o = crate::environment::Obstacle {
                name: "o".into(),
                shape: crate::environment::SolidPrimitive::cuboid(
                    rng.random_range(0.02..0.6),
                    rng.random_range(0.02..0.6),
                    rng.random_range(0.02..0.6),
                ),
                pose: crate::math::Pose {
                    position: [
                        rng.random_range(-0.8..0.8),
                        rng.random_range(-0.8..0.8),
                        rng.random_range(-0.6..0.8),
                    ],
                    orientation: [0.0, 0.0, 0.0, 1.0],
                },
            };
            let env = Environment { obstacles: vec![o] };
            let prepared = env.prepare().unwrap();
            let o = &prepared[0];
            let limits = robot.group().limits[0];
            for lb in cm.bounds.iter().filter(|b| b.frame == 1) {
                if env_pair_possible(robot.chain(), lb, o) {
                    continue;
                }
                // Pruned: the link's sphere must miss the obstacle's box at every waist angle.
                pruned += 1;
                for k in 0..=200 {
                    let mut q = vec![0.0; robot.dof()];
                    q[0] = limits.lower + (limits.upper - limits.lower) * k as f64 / 200.0;
                    let mut frames = vec![Iso::identity(); robot.chain().frame_count()];
                    robot.chain().frames_into(&q, &mut frames);
                    let c = frames[1] * lb.centre;
                    assert!(
                        sphere_box_sq_distance(&c.coords, &o.aabb_min, &o.aabb_max)
                            > lb.radius * lb.radius
                    );
                }
            }
        }
        assert!(pruned > 50, "the test must exercise pruning ({pruned})");
    }
}
