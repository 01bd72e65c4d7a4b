//! Fast forward kinematics and the Jacobian of a planning group.
//!
//! With every joint outside the group held at the fixed pose, the robot falls apart into rigid
//! *frames*: frame 0 is the root, frame `k + 1` is the child frame of the group's `k`-th joint. Every
//! link is rigidly attached to exactly one frame (the nearest group joint above it), at a constant
//! offset computed once. Forward kinematics is then one isometry product per group joint plus one
//! per link, instead of one per URDF joint.
//!
//! # Performance
//! For HIRO (7 group joints, 27 links) [`GroupChain::frames_into`] costs 7 isometry products and
//! [`GroupChain::link_poses_into`] 27 more; see `docs/PERFORMANCE.md` for measured times.

use nalgebra::{Matrix6xX, UnitQuaternion, Vector3};

use crate::math::Iso;
use crate::model::{JointKind, RobotModel};

/// The reduced kinematic tree of a planning group at a fixed pose of the other joints.
#[derive(Clone, Debug)]
pub struct GroupChain {
    /// For group joint `k`: the frame its parent link is attached to.
    parent_frame: Vec<usize>,
    /// For group joint `k`: transform from its parent frame to the joint frame at zero motion.
    offset: Vec<Iso>,
    /// For group joint `k`: its unit axis (joint frame).
    axis: Vec<nalgebra::Unit<Vector3<f64>>>,
    /// For group joint `k`: whether it is prismatic (else revolute/continuous).
    prismatic: Vec<bool>,
    /// For group joint `k`: the largest distance its motion can shift its child frame's origin
    /// (prismatic: the largest absolute limit; rotations: 0).
    travel: Vec<f64>,
    /// For each link: the frame it is attached to.
    link_frame: Vec<usize>,
    /// For each link: its constant pose in its frame.
    link_offset: Vec<Iso>,
    /// `frame_ancestor[a][b]`: frame `a` lies on the path from the root to frame `b`.
    frame_ancestor: Vec<Vec<bool>>,
}

impl GroupChain {
    /// Builds the chain for the group joints `group_joints` (joint indices, in group order) with
    /// every variable at `fixed` (one value per model variable; the group's own values are ignored).
    pub fn new(model: &RobotModel, group_joints: &[usize], fixed: &[f64]) -> Self {
        let mut zero = fixed.to_vec();
        for &j in group_joints {
            if let Some(v) = model.joints()[j].variable {
                zero[v] = 0.0;
            }
        }
        let world = model.link_poses(&zero);
        let n_links = model.links().len();
        // Frame of each link: nearest ancestor joint that is in the group.
        let group_pos = |joint: usize| group_joints.iter().position(|&g| g == joint);
        let mut link_frame = vec![0usize; n_links];
        for (ji, j) in model.joints().iter().enumerate() {
            link_frame[j.child] = match group_pos(ji) {
                Some(k) => k + 1,
                None => link_frame[j.parent],
            };
        }
        // Frame poses at zero group values: the child link pose of each group joint.
        let mut frame_zero = vec![Iso::identity(); group_joints.len() + 1];
        for (k, &j) in group_joints.iter().enumerate() {
            frame_zero[k + 1] = world[model.joints()[j].child];
        }
        let mut parent_frame = Vec::new();
        let mut offset = Vec::new();
        let mut axis = Vec::new();
        let mut prismatic = Vec::new();
        let mut travel = Vec::new();
        for &j in group_joints {
            let joint = &model.joints()[j];
            let pf = link_frame[joint.parent];
            parent_frame.push(pf);
            offset.push(frame_zero[pf].inverse() * world[joint.parent] * joint.origin);
            axis.push(joint.axis);
            prismatic.push(joint.kind == JointKind::Prismatic);
            travel.push(if joint.kind == JointKind::Prismatic {
                joint.limits.lower.abs().max(joint.limits.upper.abs())
            } else {
                0.0
            });
        }
        let link_offset = (0..n_links)
            .map(|l| frame_zero[link_frame[l]].inverse() * world[l])
            .collect();
        let n_frames = group_joints.len() + 1;
        let mut frame_ancestor = vec![vec![false; n_frames]; n_frames];
        #[allow(clippy::needless_range_loop)] // indexes a column of a square matrix
        for b in 0..n_frames {
            let mut f = b;
            loop {
                frame_ancestor[f][b] = true;
                if f == 0 {
                    break;
                }
                f = parent_frame[f - 1];
            }
        }
        GroupChain {
            parent_frame,
            offset,
            axis,
            prismatic,
            travel,
            link_frame,
            link_offset,
            frame_ancestor,
        }
    }

    /// Number of frames (group joints + 1).
    pub fn frame_count(&self) -> usize {
        self.parent_frame.len() + 1
    }

    /// The frame link `link` is attached to.
    pub fn link_frame(&self, link: usize) -> usize {
        self.link_frame[link]
    }

    /// The constant pose of link `link` in its frame.
    pub fn link_offset(&self, link: usize) -> &Iso {
        &self.link_offset[link]
    }

    /// The parent frame of frame `f > 0`.
    pub fn parent_of_frame(&self, f: usize) -> usize {
        self.parent_frame[f - 1]
    }

    /// The constant offset of group joint `k` from its parent frame.
    pub fn joint_offset(&self, k: usize) -> &Iso {
        &self.offset[k]
    }

    /// The unit axis of group joint `k`, in its joint frame.
    pub fn axis(&self, k: usize) -> nalgebra::Unit<Vector3<f64>> {
        self.axis[k]
    }

    /// Whether group joint `k` is prismatic.
    pub fn is_prismatic(&self, k: usize) -> bool {
        self.prismatic[k]
    }

    /// How far group joint `k` can shift its child frame's origin (0 for rotations).
    pub fn max_travel(&self, k: usize) -> f64 {
        self.travel[k]
    }

    /// Whether frame `a` is on the path from the root to frame `b`.
    pub fn frame_is_ancestor(&self, a: usize, b: usize) -> bool {
        self.frame_ancestor[a][b]
    }

    /// Computes every frame pose for group values `q` (unchecked; `out.len() == frame_count()`).
    #[inline]
    pub fn frames_into(&self, q: &[f64], out: &mut [Iso]) {
        out[0] = Iso::identity();
        for k in 0..self.parent_frame.len() {
            let o = &self.offset[k];
            // offset ∘ motion, composed by hand: a rotation only turns the offset's rotation; a
            // translation moves along the rotated axis.
            let local = if self.prismatic[k] {
                let shift = o.rotation * (self.axis[k].into_inner() * q[k]);
                Iso::from_parts((o.translation.vector + shift).into(), o.rotation)
            } else {
                Iso::from_parts(
                    o.translation,
                    o.rotation * UnitQuaternion::from_axis_angle(&self.axis[k], q[k]),
                )
            };
            out[k + 1] = out[self.parent_frame[k]] * local;
        }
    }

    /// Computes every link pose from the frame poses.
    #[inline]
    pub fn link_poses_into(&self, frames: &[Iso], out: &mut [Iso]) {
        for (l, o) in out.iter_mut().enumerate() {
            *o = frames[self.link_frame[l]] * self.link_offset[l];
        }
    }

    /// Pose of one link given the frame poses.
    #[inline]
    pub fn link_pose(&self, frames: &[Iso], link: usize) -> Iso {
        frames[self.link_frame[link]] * self.link_offset[link]
    }

    /// The geometric Jacobian (rows: linear x, y, z, angular x, y, z; one column per group joint)
    /// of link `link` at frame poses `frames`, expressed in the root frame.
    pub fn jacobian(&self, frames: &[Iso], link: usize) -> Matrix6xX<f64> {
        let mut j = Matrix6xX::zeros(self.parent_frame.len());
        self.jacobian_into(frames, link, &mut j);
        j
    }

    /// Like [`GroupChain::jacobian`], writing into `j` (6 × group size).
    pub fn jacobian_into(&self, frames: &[Iso], link: usize, j: &mut Matrix6xX<f64>) {
        let tip = self.link_pose(frames, link).translation.vector;
        let lf = self.link_frame[link];
        for k in 0..self.parent_frame.len() {
            if !self.frame_ancestor[k + 1][lf] {
                j.column_mut(k).fill(0.0);
                continue;
            }
            let f = &frames[k + 1];
            let z = f.rotation * self.axis[k].into_inner();
            if self.prismatic[k] {
                j.fixed_view_mut::<3, 1>(0, k).copy_from(&z);
                j.fixed_view_mut::<3, 1>(3, k).fill(0.0);
            } else {
                let lin = z.cross(&(tip - f.translation.vector));
                j.fixed_view_mut::<3, 1>(0, k).copy_from(&lin);
                j.fixed_view_mut::<3, 1>(3, k).copy_from(&z);
            }
        }
    }
}
