//! Hand-written JSON output for the hot answers (batch poses), byte for byte what serde_json
//! writes for the same structs, without its per-token overhead.
//!
//! Numbers are formatted with `zmij` exactly as [`crate::api::wire::json`] formats `f64` (non-finite
//! values are `null`, no negative zero); keys are fixed literals. Tests compare the output with serde_json's.

use crate::api::wire::PoseOut;

/// Appends `x` as serde_json would write it.
#[inline]
fn num(out: &mut Vec<u8>, buf: &mut zmij::Buffer, x: f64) {
    if x.is_finite() {
        // `-0.0 + 0.0` is `0.0`: no negative zero, as in `wire::json`.
        out.extend_from_slice(buf.format_finite(x + 0.0).as_bytes());
    } else {
        out.extend_from_slice(b"null");
    }
}

/// Appends each number with the literal bytes before it, straight-line (each literal's length is
/// known where it is copied).
macro_rules! pieces {
    ($out:expr, $buf:expr; $(($before:literal, $x:expr)),* $(,)?) => {
        $(
            $out.extend_from_slice($before);
            num($out, $buf, $x);
        )*
    };
}

/// Appends a pose: `{"position":{..},"orientation":{..},"rotation":[[..]],"rpy":{..}}`.
pub fn write_pose(out: &mut Vec<u8>, p: &PoseOut) {
    let (t, o, r, e) = (&p.position, &p.orientation, &p.rotation, &p.rpy);
    let b = &mut zmij::Buffer::new();
    pieces!(out, b;
        (b"{\"position\":{\"x\":", t.x),
        (b",\"y\":", t.y),
        (b",\"z\":", t.z),
        (b"},\"orientation\":{\"x\":", o.x),
        (b",\"y\":", o.y),
        (b",\"z\":", o.z),
        (b",\"w\":", o.w),
        (b"},\"rotation\":[[", r[0][0]),
        (b",", r[0][1]),
        (b",", r[0][2]),
        (b"],[", r[1][0]),
        (b",", r[1][1]),
        (b",", r[1][2]),
        (b"],[", r[2][0]),
        (b",", r[2][1]),
        (b",", r[2][2]),
        (b"]],\"rpy\":{\"roll\":", e.roll),
        (b",\"pitch\":", e.pitch),
        (b",\"yaw\":", e.yaw),
    );
    out.extend_from_slice(b"}}");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::api::wire::{AngleUnit, Position, Quaternion, Rpy};
    use crate::math::Se3;

    fn pose(v: [f64; 19]) -> PoseOut {
        PoseOut {
            position: Position { x: v[0], y: v[1], z: v[2] },
            orientation: Quaternion { x: v[3], y: v[4], z: v[5], w: v[6] },
            rotation: [[v[7], v[8], v[9]], [v[10], v[11], v[12]], [v[13], v[14], v[15]]],
            rpy: Rpy { roll: v[16], pitch: v[17], yaw: v[18] },
        }
    }

    #[test]
    fn the_same_bytes_as_serde_json() {
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.5,
            1e-300,
            5e-324,
            1.7976931348623157e308,
            0.1 + 0.2,
            123456789.0,
            1e21,
            1e-7,
        ];
        let mut state = 0x2545f4914f6cdd1du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            f64::from_bits(state)
        };
        for i in 0..2000 {
            let v: [f64; 19] = std::array::from_fn(|k| match i % 3 {
                0 => specials[(i + k) % specials.len()],
                1 => next(),
                _ => (next().to_bits() % 1_000_000) as f64 / 997.0 - 500.0,
            });
            let p = pose(v);
            let mut ours = Vec::new();
            write_pose(&mut ours, &p);
            assert_eq!(ours, crate::api::wire::json::to_vec(&p).unwrap());
        }
        let p = PoseOut::from_se3(&Se3::identity(), AngleUnit::Deg);
        let mut ours = Vec::new();
        write_pose(&mut ours, &p);
        assert_eq!(ours, crate::api::wire::json::to_vec(&p).unwrap());
    }
}
