//! The quads every workspace test sweeps: the default, tilt 0, odd sizes,
//! negative and grazing tilts, narrow and wide fields of view, near and
//! far distances, other check counts: flags nobody tuned the code to.

use scenes::Quad;

/// The sweep.
pub fn quads() -> [Quad; 8] {
    let q = Quad::default();
    [
        q,
        Quad { tilt_deg: 0.0, ..q },
        Quad {
            width: 333,
            height: 217,
            tilt_deg: 35.0,
            fov_deg: 75.0,
            ..q
        },
        Quad {
            width: 200,
            height: 300,
            tilt_deg: -70.0,
            fov_deg: 30.0,
            distance: 4.0,
            checks: 5,
        },
        Quad {
            width: 257,
            height: 129,
            tilt_deg: 85.0,
            fov_deg: 120.0,
            distance: 1.5,
            ..q
        },
        Quad {
            width: 101,
            height: 640,
            tilt_deg: 45.0,
            fov_deg: 100.0,
            distance: 2.0,
            checks: 3,
        },
        Quad {
            width: 300,
            height: 300,
            tilt_deg: -50.0,
            fov_deg: 50.0,
            distance: 4.0,
            checks: 6,
        },
        Quad {
            width: 400,
            height: 250,
            tilt_deg: 75.0,
            fov_deg: 90.0,
            distance: 2.0,
            checks: 10,
        },
    ]
}
