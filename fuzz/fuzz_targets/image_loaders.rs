//! The image loaders fed arbitrary bytes: a normal map, a cube-map face,
//! a horizontal cross. Never a panic; an error or an image within the
//! size limits.
#![no_main]

use libfuzzer_sys::fuzz_target;
fuzz_target!(|data: &[u8]| {
    if let Ok(map) = normals::decode_normal_map(data, "fuzz") {
        assert!(map.width() <= normals::MAX_SIDE && map.height() <= normals::MAX_SIDE);
    }
    if let Ok(img) = cubemap::decode_image(data, "fuzz") {
        assert!(img.width() <= 4 * cubemap::MAX_FACE);
        let _ = cubemap::CubeMap::from_cross(&img);
    }
});
