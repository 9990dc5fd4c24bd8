//! The mirror's fragment shader four fragments at a time, as a GPU runs
//! it: `w = normalize(-q)`, the bounce `B(w) = 2 (w·n) n - w`, `V⁻¹` and
//! the face of the direction, each step one vector operation for the
//! four ([`KeptBounce`]), for the viewer's frames.

use cubemap::lanes::{Lane, faces};
use cubemap::{CubeMap, Face};
use fearless_simd::prelude::*;
use glam::{DMat3, DVec3, Vec3};
use pipeline::LaneShader;
use scenes::Material;

/// The mirror's fragment shader of the viewer's frames: each fragment's
/// world direction `V⁻¹ B(w)` (or refracted direction) and its face kept
/// for the lookup after the pass ([`cubemap::demo::kept`]), discarded where
/// `w` or the direction has none. The mirror's bounce runs in the lanes;
/// glass, and the student's bounce (the `exercise` feature), a fragment
/// at a time.
#[derive(Clone, Copy)]
pub struct KeptBounce<'a> {
    /// The environment.
    pub env: &'a CubeMap,
    /// The camera's rotation `V`.
    pub view: DMat3,
    /// The quad's unit normal in eye space.
    pub n_hat: DVec3,
    /// Mirror or glass.
    pub material: Material,
    /// Glass's ratio of refractive indices.
    pub eta: f64,
}

impl LaneShader<3> for KeptBounce<'_> {
    type Output = Option<(DVec3, Face)>;

    fn one(&self, q: [f32; 3]) -> Option<Self::Output> {
        let q = DVec3::from_array(q.map(f64::from));
        let kept = cubemap::demo::kept;
        crate::drawing::shade_with_unit(
            self.env,
            kept,
            self.view,
            q,
            self.n_hat,
            self.material,
            self.eta,
        )
    }

    #[inline(always)]
    fn lanes<S: Simd>(&self, q: &[Lane<S>; 3]) -> [Option<Self::Output>; 4] {
        let Some((d, normal)) = self.bounced(q) else {
            let [x, y, z] = [*q[0], *q[1], *q[2]];
            let one = |n: usize| self.one([x[n], y[n], z[n]].map(|c| c as f32));
            return [one(0), one(1), one(2), one(3)];
        };
        let faces = faces(d);
        let [dx, dy, dz] = [*d[0], *d[1], *d[2]];
        let kept = |k: usize| match faces[k] {
            Some(f) if normal & (1 << k) != 0 => Some(Some((DVec3::new(dx[k], dy[k], dz[k]), f))),
            _ => None,
        };
        [kept(0), kept(1), kept(2), kept(3)]
    }
}

impl KeptBounce<'_> {
    /// The world directions `V⁻¹ B(w)` of the four fragments at eye
    /// positions `q`, with a bit set for each whose `w = normalize(-q)`
    /// exists; `None` where they are not worked out in the lanes (glass,
    /// or the student's bounce).
    #[inline(always)]
    fn bounced<S: Simd>(&self, q: &[Lane<S>; 3]) -> Option<([Lane<S>; 3], u32)> {
        if cfg!(feature = "exercise") || self.material != Material::Mirror {
            return None;
        }
        let simd = q[0].simd;
        let splat = |v: f64| Lane::splat(simd, v);
        // w = (-q).try_normalize(): glam's order, 1 / sqrt(dot), then w * rcp.
        let (x, y, z) = (-q[0], -q[1], -q[2]);
        let rcp = splat(1.0) / ((x * x + y * y) + z * z).sqrt();
        let normal = (rcp.is_finite() & rcp.simd_gt(splat(0.0))).to_bitmask() as u32;
        let (wx, wy, wz) = (x * rcp, y * rcp, z * rcp);
        // B(w) = 2 (w·n) n - w.
        let n = self.n_hat;
        let s = splat(2.0) * ((wx * splat(n.x) + wy * splat(n.y)) + wz * splat(n.z));
        let (bx, by, bz) = (
            s * splat(n.x) - wx,
            s * splat(n.y) - wy,
            s * splat(n.z) - wz,
        );
        // V⁻¹ B = Vᵀ B: component c is column c of V dotted with B, glam's order.
        let m = self.view;
        let row = |c: DVec3| (splat(c.x) * bx + splat(c.y) * by) + splat(c.z) * bz;
        Some(([row(m.x_axis), row(m.y_axis), row(m.z_axis)], normal))
    }
}

/// The mirror's whole fragment shader in the lanes, the cube map read
/// in the pass: [`KeptBounce`], then at each kept direction the texel,
/// nearest ([`CubeMap::nearest_on`]) or, with `bilinear`, bilinear
/// ([`CubeMap::bilinear_on`]); four on one face are read side by side in
/// the lanes ([`cubemap::lanes::nearest_four`],
/// [`cubemap::lanes::bilinear_four`]). What the slide-41 shader gives
/// with either filter, bit for bit.
#[derive(Clone, Copy)]
pub struct Bounced<'a> {
    /// The bounce and its face.
    pub kept: KeptBounce<'a>,
    /// Bilinear, else nearest.
    pub bilinear: bool,
}

impl Bounced<'_> {
    /// The texel at the kept direction `d` on its face `f`.
    #[inline(always)]
    fn read(&self, (d, f): (DVec3, Face)) -> [u8; 3] {
        match self.bilinear {
            true => self.kept.env.bilinear_on(f, d),
            false => self.kept.env.nearest_on(f, d),
        }
    }
}

impl LaneShader<3> for Bounced<'_> {
    type Output = [u8; 3];

    fn one(&self, q: [f32; 3]) -> Option<[u8; 3]> {
        self.kept.one(q).flatten().map(|kept| self.read(kept))
    }

    #[inline(always)]
    fn lanes<S: Simd>(&self, q: &[Lane<S>; 3]) -> [Option<[u8; 3]>; 4] {
        let kept = self.kept.lanes(q).map(Option::flatten);
        if let [Some((a, f)), Some((b, g)), Some((c, h)), Some((d, e))] = kept
            && f == g
            && f == h
            && f == e
        {
            let simd = q[0].simd;
            let r = [
                Lane::simd_from(simd, [a.x, b.x, c.x, d.x]),
                Lane::simd_from(simd, [a.y, b.y, c.y, d.y]),
                Lane::simd_from(simd, [a.z, b.z, c.z, d.z]),
            ];
            let [a, b, c, d] = match self.bilinear {
                true => cubemap::lanes::bilinear_four(self.kept.env, f, r),
                false => cubemap::lanes::nearest_four(self.kept.env, f, r),
            };
            return [Some(a), Some(b), Some(c), Some(d)];
        }
        let read = |k: Option<(DVec3, Face)>| k.map(|k| self.read(k));
        [read(kept[0]), read(kept[1]), read(kept[2]), read(kept[3])]
    }
}

/// The mirror's fragment shader of the heat map, in the lanes: the unit
/// direction `V⁻¹ B(w)` each fragment looks up ([`KeptBounce`]'s, then
/// normalized in `f32` as [`cubemap::demo::direction`] does), to compare
/// the two modes' lookups.
#[derive(Clone, Copy)]
pub struct Looked<'a>(pub KeptBounce<'a>);

impl LaneShader<3> for Looked<'_> {
    type Output = Option<Vec3>;

    fn one(&self, q: [f32; 3]) -> Option<Option<Vec3>> {
        let KeptBounce {
            env,
            view,
            n_hat,
            material,
            eta,
        } = self.0;
        let q = DVec3::from_array(q.map(f64::from));
        let direction = cubemap::demo::direction;
        crate::drawing::shade_with_unit(env, direction, view, q, n_hat, material, eta)
    }

    #[inline(always)]
    fn lanes<S: Simd>(&self, q: &[Lane<S>; 3]) -> [Option<Option<Vec3>>; 4] {
        let Some((d, normal)) = self.0.bounced(q) else {
            let [x, y, z] = [*q[0], *q[1], *q[2]];
            let one = |n: usize| self.one([x[n], y[n], z[n]].map(|c| c as f32));
            return [one(0), one(1), one(2), one(3)];
        };
        let simd = q[0].simd;
        // `d.as_vec3().try_normalize()`, glam's order, in `f32` lanes.
        let narrow = |v: Lane<S>| simd.split_f32x8(simd.narrow_f64x4(v, v)).0;
        let (x, y, z) = (narrow(d[0]), narrow(d[1]), narrow(d[2]));
        let rcp = fearless_simd::f32x4::splat(simd, 1.0) / ((x * x + y * y) + z * z).sqrt();
        let zero = fearless_simd::f32x4::splat(simd, 0.0);
        let unit = (rcp.is_finite() & rcp.simd_gt(zero)).to_bitmask() as u32;
        let [x, y, z] = [*(x * rcp), *(y * rcp), *(z * rcp)];
        let looked =
            |k: usize| (normal & unit & (1 << k) != 0).then(|| Some(Vec3::new(x[k], y[k], z[k])));
        [looked(0), looked(1), looked(2), looked(3)]
    }
}
