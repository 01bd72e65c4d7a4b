//! The robot model of the planning server: a URDF loaded into an immutable model, the planning
//! group with its fixed pose, forward and inverse kinematics of the grasp frame, and collision
//! checking with parry3d.
//!
//! Everything here is synchronous and free of I/O except reading the robot's asset files. The main
//! entry points:
//! - [`Robot::hiro`] / [`Robot::load`]: the robot, its group `left_arm_waist`, named poses, ACM;
//! - [`Robot::fk`], [`Robot::grasp_pose`], [`Robot::jacobian`]: kinematics;
//! - [`ik::solve`]: inverse kinematics of the grasp frame;
//! - [`CollisionWorld`]: the robot in an [`Environment`]: validity, contacts, distance,
//!   `check_motion`;
//! - [`Trajectory`], [`Robot::validate_trajectory`]: timed joint trajectories and their limits.
//!
//! **Architecture Invariant:** every type here is immutable after construction and `Send + Sync`,
//! so planner threads share one `Arc<Robot>` and one `CollisionWorld` per scene.

pub mod acm;
pub mod collision;
pub mod environment;
pub mod error;
pub mod ik;
pub mod kinematics;
pub mod math;
pub mod mesh;
pub mod model;
pub mod robot;
pub mod trajectory;

pub use acm::Acm;
pub use collision::{CollisionWorld, Contact, DistanceReport, MotionCheck, Penetration, Scratch};
pub use environment::{Environment, Obstacle, SolidPrimitive, SolidPrimitiveType};
pub use error::{Result, RobotError};
pub use math::{Iso, Pose};
pub use model::RobotModel;
pub use robot::{PlanningGroup, Robot, RobotConfig, RobotSpec};
pub use trajectory::{Trajectory, TrajectoryPoint};
