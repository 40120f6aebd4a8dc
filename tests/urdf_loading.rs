//! Loading a URDF with `--urdf`: the shared file gives the embedded model, and broken,
//! incomplete or non-Baxter files are refused at start-up with a message saying what is wrong.

mod common;

use std::process::Command;

use baxter_kinematics::model::{EMBEDDED_URDF, Robot, urdf};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_baxter-kinematics"))
}

fn temp_file(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("baxter-urdf-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn the_urdf_file_yields_the_embedded_model() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/model/baxter.urdf");
    let from_file = urdf::robot_from_urdf_file(&path).expect("loads");
    let embedded = Robot::embedded();
    for (a, b) in [(&from_file.left, &embedded.left), (&from_file.right, &embedded.right)] {
        assert_eq!(a.urdf_chain, b.urdf_chain);
        assert_eq!(a.dh_chain, b.dh_chain);
        assert_eq!(a.limits, b.limits);
        assert_eq!(a.bodies, b.bodies);
        assert_eq!(a.joint_names, b.joint_names);
    }
    assert_eq!(from_file.source, "baxter.urdf");
    // The embedded copy is byte for byte the URDF the reference vectors were computed from.
    let reference = common::arm_reference("left");
    assert_eq!(sha256_hex(EMBEDDED_URDF.as_bytes()), reference["meta"]["urdf_sha256"].as_str().unwrap());
}

#[test]
fn upstream_hand_name_is_accepted() {
    let text = EMBEDDED_URDF.replace("\"left_hand_link\"", "\"left_hand\"");
    let robot = urdf::robot_from_urdf_str(&text, "upstream").expect("loads");
    assert_eq!(robot.left.hand_link, "left_hand");
    assert_eq!(robot.right.hand_link, "right_hand_link");
    assert_eq!(robot.left.urdf_chain, Robot::embedded().left.urdf_chain);
}

#[test]
fn broken_incomplete_and_foreign_urdfs_are_refused_with_a_reason() {
    let cases = [
        ("not xml", "<robot name=\"x\"><link name=\"base\">".to_string(), "cannot be parsed"),
        ("missing joint", EMBEDDED_URDF.replace("name=\"left_e1\" type=\"revolute\"", "name=\"left_elbow\" type=\"revolute\""), "left_e1"),
        ("prismatic", EMBEDDED_URDF.replace("name=\"right_w1\" type=\"revolute\"", "name=\"right_w1\" type=\"prismatic\""), "right_w1"),
        (
            "no limits",
            EMBEDDED_URDF.replace(
                "<limit effort=\"15.0\" lower=\"-1.57079632679\" upper=\"2.094\" velocity=\"4.0\"/>",
                "<limit effort=\"15.0\" lower=\"0\" upper=\"0\" velocity=\"4.0\"/>",
            ),
            "lower < upper",
        ),
        ("no hand", EMBEDDED_URDF.replace("left_hand_link", "left_palm"), "hand"),
        (
            "foreign robot",
            "<robot name=\"ur5\"><link name=\"base_link\"/><link name=\"shoulder\"/><joint name=\"j1\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"shoulder\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>"
                .to_string(),
            "left_arm_mount",
        ),
    ];
    for (what, text, needle) in cases {
        let err =
            urdf::robot_from_urdf_str(&text, what).err().unwrap_or_else(|| panic!("{what} was accepted"));
        assert!(err.to_string().contains(needle), "{what}: {err}");
        // The binary refuses it at start-up, before listening.
        let path = temp_file(&format!("{}.urdf", what.replace(' ', "_")), &text);
        let out = bin()
            .args(["--urdf", path.to_str().unwrap(), "serve", "--listen", "127.0.0.1:0"])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{what}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(needle), "{what}: {stderr}");
    }
    let out = bin().args(["--urdf", "/nonexistent/baxter.urdf", "check-model"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot read"));
}

#[test]
fn check_model_summarises_a_good_urdf() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/model/baxter.urdf");
    // The URDF's folder holds no meshes: they are given by --mesh-dir (a missing mesh is refused).
    let meshes = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/baxter_description");
    let out = bin()
        .args(["--urdf", path.to_str().unwrap(), "--mesh-dir", meshes.to_str().unwrap(), "check-model"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("left arm: 7 joints, hand link left_hand_link, moving mass 20.01162 kg"),
        "{stdout}"
    );
}

/// SHA-256 (FIPS 180-4), small and test-only.
fn sha256_hex(data: &[u8]) -> String {
    const K: [u32; 64] = [
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
        0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
        0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
        0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
        0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
        0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
        0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2,
    ];
    let mut h: [u32; 8] =
        [0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19];
    let mut msg = data.to_vec();
    let bits = (data.len() as u64) * 8;
    msg.push(0x80);
    while msg.len() % 64 != 56 {
        msg.push(0);
    }
    msg.extend_from_slice(&bits.to_be_bytes());
    for chunk in msg.chunks(64) {
        let mut w = [0u32; 64];
        for i in 0..16 {
            w[i] = u32::from_be_bytes(chunk[4 * i..4 * i + 4].try_into().unwrap());
        }
        for i in 16..64 {
            let s0 = w[i - 15].rotate_right(7) ^ w[i - 15].rotate_right(18) ^ (w[i - 15] >> 3);
            let s1 = w[i - 2].rotate_right(17) ^ w[i - 2].rotate_right(19) ^ (w[i - 2] >> 10);
            w[i] = w[i - 16].wrapping_add(s0).wrapping_add(w[i - 7]).wrapping_add(s1);
        }
        let mut v = h;
        for i in 0..64 {
            let s1 = v[4].rotate_right(6) ^ v[4].rotate_right(11) ^ v[4].rotate_right(25);
            let ch = (v[4] & v[5]) ^ (!v[4] & v[6]);
            let t1 = v[7].wrapping_add(s1).wrapping_add(ch).wrapping_add(K[i]).wrapping_add(w[i]);
            let s0 = v[0].rotate_right(2) ^ v[0].rotate_right(13) ^ v[0].rotate_right(22);
            let maj = (v[0] & v[1]) ^ (v[0] & v[2]) ^ (v[1] & v[2]);
            let t2 = s0.wrapping_add(maj);
            v = [t1.wrapping_add(t2), v[0], v[1], v[2], v[3].wrapping_add(t1), v[4], v[5], v[6]];
        }
        for i in 0..8 {
            h[i] = h[i].wrapping_add(v[i]);
        }
    }
    h.iter().map(|x| format!("{x:08x}")).collect()
}
