//! Opening a headless device ([`Gpu::new`]), what the adapter reports, and
//! the Mesa environment workaround that lets wgpu's GL backend render to
//! float colour buffers.

use super::{Backend, Gpu, RuntimeError};

impl Gpu {
    /// Opens a headless adapter and device on `backend`.
    ///
    /// Passthrough shaders are requested where the adapter offers them (it
    /// must, for SPIR-V on Vulkan and GLSL on GL), and so is `SHADER_F16`,
    /// which shaders computing in `f16` need ([`Gpu::has_f16`]), and the
    /// texture formats maps may come in: `TEXTURE_FORMAT_16BIT_NORM`
    /// (16-bit PNGs) and `FLOAT32_FILTERABLE`.
    pub fn new(backend: Backend) -> Result<Gpu, RuntimeError> {
        pollster::block_on(Gpu::new_async(backend))
    }

    async fn new_async(backend: Backend) -> Result<Gpu, RuntimeError> {
        if backend == Backend::Gl {
            enable_mesa_float_color_buffers();
        }
        let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle();
        descriptor.backends = backend.wgpu();
        let instance = wgpu::Instance::new(descriptor);
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::None,
                force_fallback_adapter: false,
                compatible_surface: None,
                apply_limit_buckets: false,
            })
            .await
            .map_err(|_| RuntimeError::NoAdapter(backend))?;
        let info = adapter.get_info();
        // f16 arithmetic (lightc's `Half` tier) and the maps' texture
        // formats where the adapter has them.
        let required_features = adapter.features()
            & (wgpu::Features::PASSTHROUGH_SHADERS
                | wgpu::Features::SHADER_F16
                | wgpu::Features::TEXTURE_FORMAT_16BIT_NORM
                | wgpu::Features::FLOAT32_FILTERABLE);
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("lightc-runtime"),
                required_features,
                required_limits: adapter.limits(),
                experimental_features: wgpu::ExperimentalFeatures::disabled(),
                memory_hints: wgpu::MemoryHints::Performance,
                trace: wgpu::Trace::Off,
            })
            .await
            .map_err(|e| RuntimeError::Device(backend, e.to_string()))?;
        let uniform_alignment = u64::from(device.limits().min_uniform_buffer_offset_alignment);
        Ok(Gpu {
            backend,
            info,
            device,
            queue,
            uniform_alignment,
        })
    }

    /// The backend.
    pub fn backend(&self) -> Backend {
        self.backend
    }

    /// The adapter's name and driver, e.g. `llvmpipe (LLVM 15.0.6, 256 bits) (llvmpipe, Mesa 22.3.6)`.
    pub fn adapter_name(&self) -> String {
        let mut name = self.info.name.clone();
        if !self.info.driver.is_empty() || !self.info.driver_info.is_empty() {
            name.push_str(&format!(
                " ({}, {})",
                self.info.driver, self.info.driver_info
            ));
        }
        name
    }

    /// Whether the device was opened with `Features::SHADER_F16`: `f16`
    /// arithmetic in WGSL (`enable f16;`) and SPIR-V (`Float16`).
    pub fn has_f16(&self) -> bool {
        self.device.features().contains(wgpu::Features::SHADER_F16)
    }

    /// The sampler precision the GPU check holds this adapter's texture
    /// samples to (`docs/tolerances.md`, "Textures"). wgpu does not report
    /// `subTexelPrecisionBits` or `mipmapPrecisionBits`, so they are known
    /// values for Mesa's llvmpipe (lavapipe on Vulkan, and the same sampler
    /// code under GL) and the specification's minimums for any other
    /// adapter; on GL an sRGB texel may also be decoded after filtering.
    pub fn texture_limits(&self) -> lightc::interp::bounds::Limits {
        use lightc::interp::bounds::Limits;
        let llvmpipe = self.info.name.starts_with("llvmpipe");
        match (self.backend, llvmpipe) {
            (Backend::Vulkan, true) => Limits::LAVAPIPE,
            (Backend::Gl, true) => Limits::LLVMPIPE_GL,
            (Backend::Vulkan, false) => Limits::VULKAN_MINIMUM,
            (Backend::Gl, false) => Limits {
                srgb_after_filter: true,
                ..Limits::VULKAN_MINIMUM
            },
        }
    }

    /// The adapter's description as wgpu reports it.
    pub fn adapter_info(&self) -> &wgpu::AdapterInfo {
        &self.info
    }

    pub(super) fn check(
        &self,
        stage: &'static str,
        error: Option<wgpu::Error>,
    ) -> Result<(), RuntimeError> {
        match error {
            None => Ok(()),
            Some(e) => Err(RuntimeError::Wgpu {
                stage,
                message: e.to_string(),
            }),
        }
    }
}

/// The Mesa extension whose name wgpu's GL backend looks for before it lets
/// `Rgba32Float` be a render target.
pub const MESA_FLOAT_EXTENSION: &str = "GL_ARB_color_buffer_float";

/// Makes wgpu's GL backend see that float colour buffers are renderable on
/// Mesa.
///
/// Float colour attachments are core in OpenGL 3.0, but wgpu 30 decides
/// whether `Rgba32Float` is renderable from the extension strings alone
/// (`GL_EXT_color_buffer_float` or `GL_ARB_color_buffer_float`), and Mesa
/// lists neither in a core-profile context. `MESA_EXTENSION_OVERRIDE`
/// makes Mesa list the ARB one; drivers other than Mesa ignore it. It must
/// be set before Mesa's EGL is first loaded, so [`Gpu::new`] sets it (once,
/// before it creates the GL instance) unless the user's value already names
/// the extension, and so does `crate::gl::Context::new`: whichever opens
/// EGL first in the process, wgpu's GL backend later finds the extension.
pub(crate) fn enable_mesa_float_color_buffers() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        const VAR: &str = "MESA_EXTENSION_OVERRIDE";
        let current = std::env::var(VAR).unwrap_or_default();
        if current
            .split_whitespace()
            .any(|e| e.trim_start_matches('+') == MESA_FLOAT_EXTENSION)
        {
            return;
        }
        let value = if current.is_empty() {
            MESA_FLOAT_EXTENSION.to_string()
        } else {
            format!("{current} {MESA_FLOAT_EXTENSION}")
        };
        set_env(VAR, &value);
    });
}

#[expect(
    unsafe_code,
    reason = "Mesa reads MESA_EXTENSION_OVERRIDE from the environment only"
)]
fn set_env(var: &str, value: &str) {
    // SAFETY: `set_var` is unsafe because C code in another thread may read
    // the environment at the same time. This runs once, before this
    // process opens a GL instance; glibc never frees an environment array
    // that a concurrent `getenv` may still be reading, and Rust's own
    // readers take the same lock as `set_var`.
    unsafe { std::env::set_var(var, value) };
}
