//! Start-up of the binary with a URDF whose collision meshes are missing: refused, naming the
//! path; with `--mesh-dir` pointing at them, accepted.

use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_baxter-kinematics");

#[test]
fn a_missing_mesh_is_refused_at_start_up_with_its_path() {
    let dir = std::env::temp_dir().join(format!("baxter-cli-meshes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let urdf = dir.join("baxter.urdf");
    std::fs::write(&urdf, baxter_kinematics::model::EMBEDDED_URDF).unwrap();
    let out = Command::new(BIN).arg("--urdf").arg(&urdf).arg("check-model").output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("base_link_collision.DAE") && stderr.contains(&dir.display().to_string()),
        "{stderr}"
    );

    // The same URDF with the meshes given by --mesh-dir (the repository's copies).
    let assets = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/baxter_description");
    let out = Command::new(BIN)
        .arg("--urdf")
        .arg(&urdf)
        .args(["--mesh-dir", assets, "check-model"])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(stdout.contains("385 link pairs checked"), "{stdout}");

    // An SRDF that cannot be read is refused with its path too.
    let out = Command::new(BIN).args(["--srdf", "/nonexistent/x.srdf", "check-model"]).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr.contains("/nonexistent/x.srdf"), "{stderr}");
    std::fs::remove_dir_all(&dir).ok();
}
