//! The robot flags every binary takes: another robot description than the assets' (`--urdf`) and
//! where its meshes are found (`--package-path`, else `ROS_PACKAGE_PATH`, as ROS tools look up
//! `package://` URIs). One definition, so that the flags, their environment twins and their help
//! read the same in `aad-server`, `aad-ingest`, `aad-eval`, `aad-robot` and `aad-scene`.

use std::path::{Path, PathBuf};

use robot::RobotSpec;
use robot::mesh::PackagePath;

/// `--urdf` and `--package-path` (flatten into a binary's clap `Parser`).
#[derive(clap::Args, Clone, Debug, Default)]
pub struct RobotFlags {
    /// Another URDF for the robot (same joints; mesh collision geometry allowed), e.g. the
    /// reference HiroNX.urdf.
    #[arg(long, env = "AAD_URDF", global = true)]
    pub urdf: Option<PathBuf>,
    /// Where `package://` mesh URIs are looked up, `:`-separated (default: ROS_PACKAGE_PATH).
    #[arg(long, env = "AAD_PACKAGE_PATH", global = true)]
    pub package_path: Option<String>,
}

impl RobotFlags {
    /// The package search path: `--package-path`, else `ROS_PACKAGE_PATH`, else empty.
    pub fn package_path(&self) -> String {
        self.package_path
            .clone()
            .or_else(|| std::env::var("ROS_PACKAGE_PATH").ok())
            .unwrap_or_default()
    }

    /// The robot of `assets_dir` with these flags, its mesh parts (and a generated
    /// allowed-collision matrix of `acm_samples`) cached in `mesh_cache`.
    pub fn spec(
        &self,
        assets_dir: &Path,
        mesh_cache: Option<PathBuf>,
        acm_samples: usize,
    ) -> RobotSpec {
        RobotSpec::from_flags(
            assets_dir,
            self.urdf.clone(),
            &self.package_path(),
            mesh_cache,
            acm_samples,
        )
    }

    /// The robot [`RobotFlags::spec`] names, loaded (its mesh geometry is not kept).
    pub fn robot(
        &self,
        assets_dir: &Path,
        mesh_cache: Option<PathBuf>,
        acm_samples: usize,
    ) -> Result<std::sync::Arc<robot::Robot>, robot::RobotError> {
        let spec = self.spec(assets_dir, mesh_cache, acm_samples);
        Ok(std::sync::Arc::new(robot::Robot::from_spec(&spec)?.0))
    }

    /// [`RobotFlags::package_path`] parsed.
    pub fn package_search_path(&self) -> PackagePath {
        PackagePath::parse(&self.package_path())
    }
}
