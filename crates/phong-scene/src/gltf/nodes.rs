//! The node hierarchy of a glTF scene, walked once: each mesh, camera and light with the world
//! transform of the node that places it (`parent · local`, the local one from `matrix` or from
//! `translation · rotation · scale`).
//!
//! The scene is the file's `scene`, else its first scene, else every node that no other node
//! lists as a child (the specification leaves a file without scenes to the loader). A node
//! reached twice (a cycle, or a node with two parents, both invalid glTF) is an error, so the
//! walk always ends; so is a transform that is not finite.

use glam::Mat4;
use gltf::Document;

/// What the walk found, each with its node's world transform.
#[derive(Debug, Default)]
pub(crate) struct Instances {
    /// `(mesh index, node index, world transform)`.
    pub meshes: Vec<(usize, usize, Mat4)>,
    /// `(camera index, node index, world transform)`.
    pub cameras: Vec<(usize, usize, Mat4)>,
    /// `(light index, node index, world transform)` (`KHR_lights_punctual`).
    pub lights: Vec<(usize, usize, Mat4)>,
}

/// The root nodes of the scene to show (see the module documentation).
fn roots(document: &Document) -> Vec<usize> {
    if let Some(scene) = document
        .default_scene()
        .or_else(|| document.scenes().next())
    {
        return scene.nodes().map(|n| n.index()).collect();
    }
    let mut is_child = vec![false; document.nodes().len()];
    for node in document.nodes() {
        for child in node.children() {
            if let Some(c) = is_child.get_mut(child.index()) {
                *c = true;
            }
        }
    }
    (0..is_child.len()).filter(|&i| !is_child[i]).collect()
}

/// Walks the scene (see the module documentation).
pub(crate) fn walk(document: &Document) -> Result<Instances, String> {
    let nodes: Vec<gltf::Node<'_>> = document.nodes().collect();
    let mut seen = vec![false; nodes.len()];
    let mut out = Instances::default();
    let mut stack: Vec<(usize, Mat4)> = roots(document)
        .into_iter()
        .rev()
        .map(|i| (i, Mat4::IDENTITY))
        .collect();
    while let Some((i, parent)) = stack.pop() {
        let node = nodes
            .get(i)
            .ok_or_else(|| format!("the scene names node {i}, which does not exist"))?;
        if std::mem::replace(&mut seen[i], true) {
            return Err(format!(
                "node {i} is reached twice (a cycle or a second parent); a node has one parent"
            ));
        }
        let local = Mat4::from_cols_array_2d(&node.transform().matrix());
        let world = parent * local;
        if !world.is_finite() {
            return Err(format!("node {i}: its world transform is not finite"));
        }
        if let Some(mesh) = node.mesh() {
            out.meshes.push((mesh.index(), i, world));
        }
        if let Some(camera) = node.camera() {
            out.cameras.push((camera.index(), i, world));
        }
        if let Some(light) = node.light() {
            out.lights.push((light.index(), i, world));
        }
        // Reversed so the children come off the stack in file order.
        let children: Vec<usize> = node.children().map(|c| c.index()).collect();
        for c in children.into_iter().rev() {
            stack.push((c, world));
        }
    }
    Ok(out)
}
