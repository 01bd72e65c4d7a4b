//! Development aid: scans right-arm parking poses that are free with the primitive model.
use robot::{Acm, Robot, RobotConfig, RobotModel, assets_dir};
fn main() {
    let dir = assets_dir().join("hiro");
    let cfg0 = RobotConfig::from_file(&dir.join("robot.toml")).unwrap();
    let model = RobotModel::from_urdf_file(&dir.join("hiro.urdf")).unwrap();
    let acm = Acm::from_file(&dir.join("hiro.acm.toml")).unwrap();
    for j0 in [0.0, 0.3, -0.3] {
        for j1 in [-0.6, -0.4, -0.2, 0.0, 0.2, 0.4, 0.6] {
            for j2 in [0.0, -0.5, -1.0, -1.5, -2.0] {
                let mut cfg = cfg0.clone();
                cfg.fixed_pose.insert("RARM_JOINT0".into(), j0);
                cfg.fixed_pose.insert("RARM_JOINT1".into(), j1);
                cfg.fixed_pose.insert("RARM_JOINT2".into(), j2);
                match Robot::from_parts(model.clone(), &cfg, acm.clone()) {
                    Ok(r) => {
                        let poses = r.fk(r.named_pose("home").unwrap()).unwrap();
                        let g = poses[r.model().link_id("RARM_GRASP_Link").unwrap()]
                            .translation
                            .vector;
                        println!(
                            "ok j0 {j0} j1 {j1} j2 {j2}: right hand at {:.3} {:.3} {:.3}",
                            g.x, g.y, g.z
                        );
                    }
                    Err(_) => {}
                }
            }
        }
    }
}
