//! Scenes built in code for the rasterizer's tests and examples: spheres on a plane lit by
//! every light type, and a small smooth triangle mesh, so nothing depends on the loaders.
#![allow(dead_code)]

pub mod compare;
pub mod rng;
pub mod target;

use phong_model::light::SpotCone;
use phong_model::{
    AmbientLight, Attenuation, Camera, DirectionalLight, Light, Material, Mesh, Object,
    OutputTransform, Plane, PointLight, Scene, ShadingMode, Sphere, SpotLight, Vec2, Vec3,
};
use std::sync::Arc;

/// `scene` rasterized on a pool of `threads` threads.
pub fn render_with_threads(scene: &Arc<Scene>, threads: usize) -> phong_model::Image {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool");
    pool.install(|| {
        let mut r = phong_raster::Rasterizer::new(scene.clone()).expect("rasterizer");
        phong_model::Renderer::render(&mut r, &phong_model::NoProgress).expect("render")
    })
}

/// A UV sphere mesh of `slices × stacks` quads (poles as fans) with exact unit normals and
/// texture coordinates, counter-clockwise seen from outside.
pub fn uv_sphere(center: Vec3, radius: f32, slices: u32, stacks: u32, material: u32) -> Mesh {
    let mut m = Mesh {
        name: "uv_sphere".into(),
        two_sided: true,
        ..Mesh::default()
    };
    for j in 0..=stacks {
        let theta = std::f32::consts::PI * j as f32 / stacks as f32;
        for i in 0..=slices {
            let phi = 2.0 * std::f32::consts::PI * i as f32 / slices as f32;
            let n = Vec3::new(
                theta.sin() * phi.cos(),
                theta.cos(),
                -theta.sin() * phi.sin(),
            );
            m.positions.push(center + radius * n);
            m.normals.push(n);
            m.uvs.push(Vec2::new(
                i as f32 / slices as f32,
                1.0 - j as f32 / stacks as f32,
            ));
        }
    }
    let row = slices + 1;
    for j in 0..stacks {
        for i in 0..slices {
            let a = j * row + i;
            let b = a + row;
            if j != 0 {
                m.triangles.push([a, b, a + 1]);
            }
            if j != stacks - 1 {
                m.triangles.push([a + 1, b, b + 1]);
            }
        }
    }
    m.triangle_materials = vec![material; m.triangles.len()];
    m
}

fn material(name: &str, diffuse: Vec3, specular: Vec3, shininess: f32) -> Material {
    Material {
        name: name.into(),
        ambient: diffuse,
        diffuse,
        specular,
        shininess,
        ..Material::default()
    }
}

/// Every light type of `MODEL.md`, with attenuation, a range, a soft spot edge, a spot
/// exponent and a per-light ambient term.
pub fn all_lights() -> Vec<Light> {
    let mut spot = SpotLight {
        position: Vec3::new(-1.5, 4.0, 1.0),
        direction: Vec3::new(0.3, -1.0, -0.2).normalize(),
        diffuse: Vec3::new(1.0, 0.9, 0.6),
        specular: Vec3::new(1.0, 0.9, 0.6),
        ambient: Vec3::ZERO,
        attenuation: Attenuation {
            coefficients: [1.0, 0.05, 0.02],
            range: None,
        },
        cone: SpotCone::new(35f32.to_radians()),
    };
    spot.cone.cos_inner = Some(25f32.to_radians().cos());
    spot.cone.exponent = 2.0;
    let mut point = PointLight::new(Vec3::new(3.0, 3.0, 3.0));
    point.attenuation = Attenuation {
        coefficients: [1.0, 0.0, 0.03],
        range: None,
    };
    point.ambient = Vec3::splat(0.02);
    let mut ranged = PointLight::new(Vec3::new(-2.5, 1.5, 2.5));
    ranged.diffuse = Vec3::new(0.3, 0.5, 1.0);
    ranged.specular = Vec3::new(0.3, 0.5, 1.0);
    ranged.attenuation = Attenuation {
        coefficients: [0.0, 0.0, 1.0],
        range: Some(6.0),
    };
    let mut dir = DirectionalLight::new(Vec3::new(-0.4, -1.0, -0.6));
    dir.diffuse = Vec3::splat(0.25);
    dir.specular = Vec3::splat(0.25);
    vec![
        Light::Ambient(AmbientLight {
            color: Vec3::splat(0.08),
        }),
        Light::Point(point),
        Light::Spot(SpotLight { ..spot }),
        Light::Point(ranged),
        Light::Directional(dir),
    ]
}

/// Three analytic spheres and a smooth mesh sphere on a ground plane, under [`all_lights`],
/// `width × height`, shadows off, `max_depth` 1, linear output (so 8-bit differences are
/// differences of the formula, not of the sRGB curve's steep foot).
pub fn spheres_scene(width: u32, height: u32) -> Scene {
    let mut s = Scene {
        camera: Camera {
            eye: Vec3::new(0.0, 2.2, 6.5),
            target: Vec3::new(0.0, 0.6, 0.0),
            up: Vec3::Y,
            fov: 45f32.to_radians(),
        },
        ..Scene::default()
    };
    s.settings.width = width;
    s.settings.height = height;
    s.settings.shadows = Some(false);
    s.settings.max_depth = 1;
    s.settings.output = OutputTransform::Linear;
    s.settings.background = Vec3::new(0.05, 0.05, 0.1);
    s.materials = vec![
        material("ground", Vec3::new(0.6, 0.6, 0.55), Vec3::splat(0.2), 16.0),
        material("red", Vec3::new(0.8, 0.15, 0.1), Vec3::splat(0.9), 64.0),
        material("green", Vec3::new(0.2, 0.7, 0.25), Vec3::splat(0.5), 8.0),
        material(
            "blue",
            Vec3::new(0.15, 0.25, 0.8),
            Vec3::new(1.0, 0.8, 0.6),
            200.0,
        ),
        material(
            "gold",
            Vec3::new(0.75, 0.6, 0.2),
            Vec3::new(0.9, 0.8, 0.4),
            32.0,
        ),
    ];
    s.materials[2].emission = Vec3::new(0.05, 0.0, 0.0);
    s.lights = all_lights();
    s.objects = vec![
        Object::Plane(Plane {
            point: Vec3::ZERO,
            normal: Vec3::Y,
            material: 0,
            two_sided: true,
        }),
        Object::Sphere(Sphere {
            center: Vec3::new(-1.3, 0.8, 0.0),
            radius: 0.8,
            material: 1,
            two_sided: true,
        }),
        Object::Sphere(Sphere {
            center: Vec3::new(0.6, 0.5, 1.2),
            radius: 0.5,
            material: 2,
            two_sided: true,
        }),
        Object::Sphere(Sphere {
            center: Vec3::new(1.5, 1.0, -0.8),
            radius: 1.0,
            material: 3,
            two_sided: true,
        }),
        Object::Mesh(Arc::new(uv_sphere(
            Vec3::new(-0.2, 0.45, 2.3),
            0.45,
            24,
            12,
            4,
        ))),
    ];
    s
}

/// [`spheres_scene`] with the mesh's shading mode changed.
pub fn with_mesh_shading(mut s: Scene, mode: ShadingMode) -> Scene {
    for o in &mut s.objects {
        if let Object::Mesh(m) = o {
            let mut mesh = (**m).clone();
            mesh.shading = mode;
            *m = Arc::new(mesh);
        }
    }
    s
}

/// A square of side `2·half` in the plane `y = 0` as two triangles facing +y, with normals and
/// texture coordinates repeating `repeat` times across it.
pub fn ground_quad(half: f32, repeat: f32, material: u32) -> Mesh {
    Mesh {
        name: "ground".into(),
        positions: vec![
            Vec3::new(-half, 0.0, -half),
            Vec3::new(half, 0.0, -half),
            Vec3::new(half, 0.0, half),
            Vec3::new(-half, 0.0, half),
        ],
        normals: vec![Vec3::Y; 4],
        uvs: vec![
            Vec2::new(0.0, 0.0),
            Vec2::new(repeat, 0.0),
            Vec2::new(repeat, repeat),
            Vec2::new(0.0, repeat),
        ],
        // Counter-clockwise seen from above (+y).
        triangles: vec![[0, 2, 1], [0, 3, 2]],
        triangle_materials: vec![material; 2],
        shading: ShadingMode::Phong,
        two_sided: true,
        ..Default::default()
    }
}

/// An 8×8 checkerboard of two colours, linear RGB.
pub fn checker(a: Vec3, b: Vec3) -> phong_model::Texture {
    let texels = (0..64)
        .map(|k| if (k % 8 + k / 8) % 2 == 0 { a } else { b })
        .collect();
    phong_model::Texture::new(8, 8, texels)
}

/// [`spheres_scene`] with its analytic ground plane replaced by a large mesh quad (which runs
/// behind the camera, so the near plane clips it) with a checkerboard diffuse map.
pub fn textured_ground_scene(width: u32, height: u32) -> Scene {
    let mut s = spheres_scene(width, height);
    s.materials[0].diffuse_map = Some(Arc::new(checker(Vec3::ONE, Vec3::splat(0.2))));
    s.objects[0] = Object::Mesh(Arc::new(ground_quad(40.0, 20.0, 0)));
    s
}

/// A closed, consistently oriented box (8 shared vertices, 12 triangles counter-clockwise from
/// outside) with corner normals pointing out.
pub fn closed_box(center: Vec3, half: f32, material: u32) -> Mesh {
    let corners: Vec<Vec3> = (0..8)
        .map(|k| {
            Vec3::new(
                if k & 1 == 0 { -1.0 } else { 1.0 },
                if k & 2 == 0 { -1.0 } else { 1.0 },
                if k & 4 == 0 { -1.0 } else { 1.0 },
            )
        })
        .collect();
    // Faces as quads (counter-clockwise from outside), split into two triangles each.
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let triangles = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect::<Vec<_>>();
    Mesh {
        name: "box".into(),
        positions: corners.iter().map(|c| center + half * *c).collect(),
        normals: corners.iter().map(|c| c.normalize()).collect(),
        uvs: Vec::new(),
        triangle_materials: vec![material; triangles.len()],
        triangles,
        shading: ShadingMode::Phong,
        two_sided: true,
        ..Default::default()
    }
}
