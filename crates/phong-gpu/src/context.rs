//! The headless wgpu device: an adapter found without a window (any backend wgpu has, Mesa's
//! software Vulkan driver lavapipe included), a device with the limits this back end needs, and
//! the error type of the crate.

use thiserror::Error;

/// Storage buffers one shader stage of this back end binds (the shading pass: twelve).
const STORAGE_BUFFERS_PER_STAGE: u32 = 12;

/// Why the GPU back end could not start or render.
#[derive(Debug, Error)]
pub enum GpuError {
    /// No GPU adapter (hardware or software) is available.
    #[error("no GPU adapter found ({0}); install a Vulkan driver (e.g. Debian's mesa-vulkan-drivers) or use --backend raster")]
    NoAdapter(String),
    /// The adapter refused the device this back end needs.
    #[error("the GPU adapter {adapter} cannot provide the device this back end needs: {reason}")]
    Device {
        /// The adapter's name.
        adapter: String,
        /// What went wrong.
        reason: String,
    },
    /// The scene asks for something this back end does not draw yet.
    #[error("the gpu back end does not support {0} yet; use --backend raster")]
    Unsupported(String),
    /// The scene does not fit the device (buffer sizes, texture sides).
    #[error("the scene does not fit the GPU: {0}")]
    TooLarge(String),
    /// wgpu reported an error while setting up or rendering (a bug of this back end).
    #[error("GPU error: {0}")]
    Wgpu(String),
    /// The scene is inconsistent (a bug in its loader, or a hand-built scene).
    #[error("invalid scene: {0}")]
    InvalidScene(String),
}

/// A device and its queue.
pub struct GpuContext {
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// What the adapter is (name, driver, backend), for messages and benchmarks.
    pub info: wgpu::AdapterInfo,
}

impl GpuContext {
    /// Opens the first adapter wgpu finds (high performance preferred), without a surface.
    ///
    /// Errors with [`GpuError::NoAdapter`] where there is none, so callers can say so in one line.
    pub fn new() -> Result<GpuContext, GpuError> {
        pollster::block_on(Self::open())
    }

    async fn open() -> Result<GpuContext, GpuError> {
        // Vulkan/Metal/DX12 first; OpenGL only where none exists (its EGL probe prints noise on
        // headless machines). `WGPU_BACKEND` overrides both.
        let from_env = wgpu::Backends::from_env();
        let mut result = Self::open_with(from_env.unwrap_or(wgpu::Backends::PRIMARY)).await;
        if from_env.is_none() && matches!(result, Err(GpuError::NoAdapter(_))) {
            result = Self::open_with(wgpu::Backends::SECONDARY).await;
        }
        result
    }

    async fn open_with(backends: wgpu::Backends) -> Result<GpuContext, GpuError> {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        desc.backends = backends;
        let instance = wgpu::Instance::new(desc);
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::HighPerformance,
                force_fallback_adapter: false,
                compatible_surface: None,
                apply_limit_buckets: false,
            })
            .await
            .map_err(|e| GpuError::NoAdapter(e.to_string()))?;
        let info = adapter.get_info();
        let have = adapter.limits();
        let limits = wgpu::Limits {
            max_storage_buffers_per_shader_stage: STORAGE_BUFFERS_PER_STAGE,
            max_storage_buffer_binding_size: have.max_storage_buffer_binding_size,
            max_buffer_size: have.max_buffer_size,
            max_texture_dimension_2d: have.max_texture_dimension_2d,
            ..wgpu::Limits::default()
        };
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("phong-gpu"),
                required_features: wgpu::Features::empty(),
                required_limits: limits,
                experimental_features: wgpu::ExperimentalFeatures::disabled(),
                memory_hints: wgpu::MemoryHints::Performance,
                trace: wgpu::Trace::Off,
            })
            .await
            .map_err(|e| GpuError::Device {
                adapter: info.name.clone(),
                reason: e.to_string(),
            })?;
        Ok(GpuContext {
            device,
            queue,
            info,
        })
    }

    /// A one-line description of the adapter: name, driver and backend.
    pub fn describe(&self) -> String {
        let i = &self.info;
        format!(
            "{} ({} {}, {:?})",
            i.name, i.driver, i.driver_info, i.backend
        )
    }

    /// Runs `f` and turns any wgpu validation or out-of-memory error it caused into a
    /// [`GpuError::Wgpu`] (instead of wgpu's default handler, which panics).
    pub fn checked<T>(&self, f: impl FnOnce() -> T) -> Result<T, GpuError> {
        let memory = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let value = f();
        let v = pollster::block_on(validation.pop());
        let m = pollster::block_on(memory.pop());
        match v.or(m) {
            Some(e) => Err(GpuError::Wgpu(e.to_string())),
            None => Ok(value),
        }
    }
}
