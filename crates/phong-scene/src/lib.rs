//! phong's scene files and model loaders.
