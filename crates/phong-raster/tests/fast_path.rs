//! The shading pass's fast path for groups of sixteen smooth triangles of one or two materials
//! (`surface8::smooth_triangles8`) gives bit for bit the geometry and materials that the general
//! `surfaces8` gives the same group, and declines every group it does not cover.

mod common;

use common::rng::Rng;
use phong_model::{Scene, Vec3};
use phong_raster::aa::SampleGrid;
use phong_raster::raster::NO_BARY;
use phong_raster::scene_data::{Primitive, SceneData, NO_PRIMITIVE};
use phong_raster::shade8::{Geom8, Mat8};
use phong_raster::simd::portable::Portable;
use phong_raster::simd::{LaneMask, Lanes, LANES};
use phong_raster::surface8::{smooth_triangles8, surfaces8, Hits};
use phong_raster::view::View;
use std::sync::Arc;

/// The bits of every lane of a geometry, to compare exactly.
fn bits(g: &Geom8<Portable>) -> Vec<u32> {
    let mut out = Vec::new();
    for v in [g.p, g.n, g.v] {
        for c in [v.x, v.y, v.z] {
            out.extend(c.to_array().iter().map(|f| f.to_bits()));
        }
    }
    out.extend(g.two_sided.to_bools().iter().map(|&b| b as u32));
    out
}

/// The bits of every lane of the materials.
fn mat_bits(m: &Mat8<Portable>) -> Vec<u32> {
    let mut out = Vec::new();
    for v in [m.ka, m.kd, m.ks, m.ke] {
        for c in [v.x, v.y, v.z] {
            out.extend(c.to_array().iter().map(|f| f.to_bits()));
        }
    }
    out.extend(m.alpha.to_array().iter().map(|f| f.to_bits()));
    out
}

/// The common scene plus two smooth mesh spheres of other materials, one of them one-sided:
/// triangles of three materials.
fn scene() -> Scene {
    let mut s = common::spheres_scene(64, 48);
    let mut m = common::uv_sphere(Vec3::new(1.5, 0.5, -1.0), 0.5, 12, 6, 1);
    m.two_sided = false;
    s.objects.push(phong_model::Object::Mesh(Arc::new(m)));
    let m = common::uv_sphere(Vec3::new(-1.5, 0.5, -1.0), 0.4, 10, 5, 2);
    s.objects.push(phong_model::Object::Mesh(Arc::new(m)));
    s
}

#[test]
fn fast_path_matches_the_general_path() {
    let scene = Arc::new(scene());
    let data = SceneData::new(scene.clone()).unwrap();
    let view = View::new(&scene, SampleGrid::new(1), data.bounds);
    let tris = data.triangle_count();
    assert!(tris > 100);
    // Triangles grouped by material, so some groups share one.
    let mut by_material: Vec<Vec<u32>> = Vec::new();
    for t in 0..tris {
        let m = (data.tri_shade[t as usize].info & phong_raster::scene_data::INFO_MATERIAL_MASK)
            as usize;
        if by_material.len() <= m {
            by_material.resize(m + 1, Vec::new());
        }
        by_material[m].push(t);
    }
    let groups: Vec<&Vec<u32>> = by_material.iter().filter(|g| !g.is_empty()).collect();
    assert_eq!(groups.len(), 3, "the scene has meshes of three materials");
    let sphere_id = data.id_of(Primitive::Sphere(0));
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut taken, mut taken_two, mut declined) = (0, 0, 0);
    for case in 0..4000 {
        let own = groups[case % groups.len()];
        let mut ids = [0u32; LANES];
        let mut keys = [0f32; LANES];
        let mut bary = [[0f32; 2]; LANES];
        for l in 0..LANES {
            let t = own[(rng.next() * own.len() as f32) as usize % own.len()];
            ids[l] = data.id_of(Primitive::Triangle(t));
            keys[l] = rng.range(0.05, 1.0);
            let (u, v) = (rng.next(), rng.next());
            let (u, v) = if u + v > 1.0 {
                (1.0 - u, 1.0 - v)
            } else {
                (u, v)
            };
            bary[l] = [u * keys[l], v * keys[l]];
        }
        // A third of the groups break the fast path's conditions in one lane.
        let lane = (rng.next() * LANES as f32) as usize % LANES;
        let breaker = case % 9;
        match breaker {
            0 => ids[lane] = NO_PRIMITIVE,
            1 => ids[lane] = sphere_id,
            2 => bary[lane] = NO_BARY,
            _ => {}
        }
        // Some groups hold a second material in another lane (taken), a few a third
        // (declined).
        let other = groups[(case + 1) % groups.len()];
        if case % 7 == 0 {
            ids[(lane + 5) % LANES] = data.id_of(Primitive::Triangle(other[0]));
        }
        let third = case % 13 == 0;
        if third {
            ids[(lane + 9) % LANES] = data.id_of(Primitive::Triangle(other[0]));
            let last = groups[(case + 2) % groups.len()];
            ids[(lane + 10) % LANES] = data.id_of(Primitive::Triangle(last[0]));
        }
        let n = if case % 11 == 0 { 5 } else { LANES };
        let hits = Hits {
            ids: &ids[..n],
            keys: &keys[..n],
            bary: &bary[..n],
        };
        let (i0, j) = (8 * (case as u32 % 7), case as u32 % 48);
        let fast = smooth_triangles8::<Portable>(&data, &view, &hits, i0, j);
        let general = surfaces8::<Portable>(&data, &view, &[], &hits, i0, j, Vec3::ZERO);
        let breaks = breaker <= 2 || third || n < LANES;
        match fast {
            Some((geom, mat, m)) => {
                assert!(
                    !breaks,
                    "case {case}: the fast path took a group it must decline"
                );
                assert!(general.lit.iter().all(|&b| b), "case {case}");
                assert_eq!(general.material, m, "case {case}");
                assert_eq!(m.is_none(), case % 7 == 0, "case {case}");
                assert_eq!(bits(&geom), bits(&general.geom), "case {case}");
                assert_eq!(mat_bits(&mat), mat_bits(&general.mat), "case {case}");
                taken += 1;
                taken_two += m.is_none() as u32;
            }
            None => {
                assert!(breaks, "case {case}: a group it covers declined");
                declined += 1;
            }
        }
    }
    assert!(
        taken > 1500 && taken_two > 200 && declined > 1000,
        "{taken} taken ({taken_two} of two materials), {declined} declined"
    );
}
