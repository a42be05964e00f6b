//! The render thread: renders the newest scene with the chosen back end through the
//! [`Renderer`] trait, so the window stays responsive while a ray-traced pass runs.
//!
//! The window sends a [`Job`] whenever anything changes; the thread always starts on the newest
//! one and drops the others. Images are reused: the window hands each shown [`Image`] back
//! ([`Worker::recycle`]) and the next frame renders into it with `render_into`. Progressive ray
//! tracing renders the scene again at 1, 4, 16 and 64 samples per pixel (stratified, so each
//! pass refines the last), showing each pass as it ends and restarting on a newer job.

use crate::backend::{Backend, Backends};
use phong_model::{Image, Scene};
use std::sync::mpsc::{channel, Receiver, Sender, TryRecvError};
use std::sync::Arc;
use std::time::Instant;

/// The samples per pixel of the progressive ray tracer's passes.
pub const PROGRESSIVE_PASSES: [u32; 4] = [1, 4, 16, 64];

/// What to render.
#[derive(Clone, Debug)]
pub struct Job {
    /// The scene as edited.
    pub scene: Arc<Scene>,
    /// The back end.
    pub backend: Backend,
    /// Increases with every edit; frames carry it so stale ones can be told apart.
    pub generation: u64,
    /// Refine the ray tracer over [`PROGRESSIVE_PASSES`]; `false`: one pass at the scene's own
    /// samples (the scripted screenshot).
    pub progressive: bool,
}

/// A finished frame.
#[derive(Debug)]
pub struct Frame {
    /// The linear image.
    pub image: Image,
    /// The job it answers.
    pub generation: u64,
    /// The back end that rendered it.
    pub backend: Backend,
    /// Samples per pixel of this pass.
    pub samples: u32,
    /// Whether no further pass of this job follows.
    pub last: bool,
    /// Milliseconds the back end took (set-up included).
    pub render_ms: f64,
}

/// What the render thread reports.
#[derive(Debug)]
pub enum Report {
    /// A frame (or progressive pass) is ready.
    Frame(Frame),
    /// The back end could not render the job.
    Failed {
        /// The job.
        generation: u64,
        /// The back end.
        backend: Backend,
        /// Why, for the status line.
        message: String,
    },
}

/// The handle the window holds on the render thread.
pub struct Worker {
    jobs: Sender<Job>,
    reports: Receiver<Report>,
    recycled: Sender<Image>,
}

impl Worker {
    /// Starts the thread; `wake` is called after every report (the window's repaint request).
    pub fn start(wake: impl Fn() + Send + 'static) -> Worker {
        let (jobs, job_rx) = channel::<Job>();
        let (report_tx, reports) = channel();
        let (recycled, recycle_rx) = channel();
        std::thread::Builder::new()
            .name("phong-view render".into())
            .spawn(move || run(&job_rx, &report_tx, &recycle_rx, &wake))
            .ok();
        Worker {
            jobs,
            reports,
            recycled,
        }
    }

    /// Asks for a render (the thread skips to the newest job it has).
    pub fn submit(&self, job: Job) {
        let _ = self.jobs.send(job);
    }

    /// The next report, if one is ready.
    pub fn poll(&self) -> Option<Report> {
        self.reports.try_recv().ok()
    }

    /// Gives an image back to be rendered into again.
    pub fn recycle(&self, image: Image) {
        let _ = self.recycled.send(image);
    }
}

/// The newest of `job` and whatever is queued behind it.
fn newest(mut job: Job, jobs: &Receiver<Job>) -> Job {
    while let Ok(next) = jobs.try_recv() {
        job = next;
    }
    job
}

/// The thread's loop; ends when the window drops its [`Worker`].
fn run(
    jobs: &Receiver<Job>,
    reports: &Sender<Report>,
    recycled: &Receiver<Image>,
    wake: &dyn Fn(),
) {
    let mut backends = Backends::default();
    let mut pending: Option<Job> = None;
    loop {
        let job = match pending.take() {
            Some(job) => job,
            None => match jobs.recv() {
                Ok(job) => job,
                Err(_) => return,
            },
        };
        let job = newest(job, jobs);
        let passes: Vec<u32> = if job.backend == Backend::Trace && job.progressive {
            PROGRESSIVE_PASSES.to_vec()
        } else {
            vec![job.scene.settings.samples]
        };
        for (i, &samples) in passes.iter().enumerate() {
            match jobs.try_recv() {
                Ok(next) => {
                    pending = Some(newest(next, jobs));
                    break;
                }
                Err(TryRecvError::Disconnected) => return,
                Err(TryRecvError::Empty) => {}
            }
            let mut target = recycled.try_recv().unwrap_or_default();
            let start = Instant::now();
            let result = backends.render(job.backend, &job.scene, samples, &mut target);
            let render_ms = start.elapsed().as_secs_f64() * 1e3;
            let report = match result {
                Ok(()) => Report::Frame(Frame {
                    image: target,
                    generation: job.generation,
                    backend: job.backend,
                    samples,
                    last: i + 1 == passes.len(),
                    render_ms,
                }),
                Err(message) => Report::Failed {
                    generation: job.generation,
                    backend: job.backend,
                    message,
                },
            };
            let failed = matches!(report, Report::Failed { .. });
            if reports.send(report).is_err() {
                return;
            }
            wake();
            if failed {
                break;
            }
        }
    }
}

/// Renders one job on the calling thread, with no progressive passes: what a test or a
/// scripted run needs without a window.
pub fn render_once(backend: Backend, scene: &Arc<Scene>) -> Result<Image, String> {
    let mut image = Image::default();
    Backends::default().render(backend, scene, scene.settings.samples, &mut image)?;
    Ok(image)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    /// How long a test waits for the render thread before failing.
    const WAIT: Duration = Duration::from_secs(60);

    fn tiny_demo() -> Arc<Scene> {
        let mut scene = phong_scene::demo_scene().scene;
        scene.settings.width = 32;
        scene.settings.height = 24;
        Arc::new(scene)
    }

    fn next_frame(w: &Worker) -> Frame {
        let start = Instant::now();
        loop {
            match w.poll() {
                Some(Report::Frame(f)) => return f,
                Some(Report::Failed { message, .. }) => panic!("render failed: {message}"),
                None if start.elapsed() > WAIT => panic!("no frame"),
                None => std::thread::sleep(Duration::from_millis(5)),
            }
        }
    }

    #[test]
    fn progressive_tracing_reports_every_pass_in_order() {
        let w = Worker::start(|| {});
        w.submit(Job {
            scene: tiny_demo(),
            backend: Backend::Trace,
            generation: 7,
            progressive: true,
        });
        let samples: Vec<(u32, bool, u64)> = (0..PROGRESSIVE_PASSES.len())
            .map(|_| next_frame(&w))
            .map(|f| (f.samples, f.last, f.generation))
            .collect();
        assert_eq!(
            samples,
            vec![(1, false, 7), (4, false, 7), (16, false, 7), (64, true, 7)]
        );
    }

    #[test]
    fn a_raster_frame_has_the_scene_size() {
        let w = Worker::start(|| {});
        w.submit(Job {
            scene: tiny_demo(),
            backend: Backend::Raster,
            generation: 1,
            progressive: true,
        });
        let f = next_frame(&w);
        assert_eq!((f.image.width, f.image.height, f.last), (32, 24, true));
    }
}
