//! The worker thread that flies the screen's [`Job`]s, so that the event loop never waits for a
//! flight: a slot holding the newest jobs not yet started (a new flight of the screen replaces
//! the flight and the preview still waiting, so a burst of keys never queues up flights of states
//! already left behind; a search waits beside them), taken the screen's flight first, then a
//! search, then a preview, then a map (asked for only while the Map tab shows), then the flight
//! box's forgiveness; and a channel for the results. A job that can be stopped (the batches) gives way: when a job that goes before it
//! is handed over while it runs, its stop flag is set, it ends early with nothing, and the UI
//! asks for it again afterwards. So a map never holds up a search on the thread they share.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, TryRecvError, channel};
use std::sync::{Arc, Condvar, Mutex};

use super::app::{Job, JobKind, JobResult};

/// The jobs not yet started, and whether the UI has gone.
#[derive(Default)]
struct Slot {
    jobs: Vec<Job>,
    closed: bool,
    /// The job being flown: its priority and, if it can be stopped, its stop flag.
    running: Option<(u8, Option<Arc<AtomicBool>>)>,
}

/// The order jobs are taken in: the flight on screen, a search, a preview, a map, the
/// forgiveness (a thousand flights, drawn in one row, after the map the Map tab is showing).
fn priority(job: &Job) -> u8 {
    match job.kind {
        JobKind::Main => 0,
        JobKind::Search { .. } => 1,
        JobKind::Preview { .. } => 2,
        JobKind::Map { .. } => 3,
        JobKind::Forgiveness { .. } => 4,
    }
}

/// A thread that flies jobs one at a time.
pub struct Worker {
    slot: Arc<(Mutex<Slot>, Condvar)>,
    results: Receiver<JobResult>,
    /// Jobs submitted and not yet answered.
    outstanding: std::cell::Cell<usize>,
}

impl Worker {
    /// Starts the thread.
    pub fn start() -> Worker {
        let slot = Arc::new((Mutex::new(Slot::default()), Condvar::new()));
        let (send, results) = channel();
        let theirs = Arc::clone(&slot);
        std::thread::Builder::new()
            .name("boomsim-flights".to_string())
            .spawn(move || {
                let (lock, ready) = &*theirs;
                loop {
                    let job = {
                        let Ok(mut slot) = lock.lock() else { return };
                        loop {
                            if slot.closed {
                                return;
                            }
                            if let Some(i) =
                                (0..slot.jobs.len()).min_by_key(|&i| priority(&slot.jobs[i]))
                            {
                                let job = slot.jobs.remove(i);
                                slot.running = Some((priority(&job), job.cancel.clone()));
                                break job;
                            }
                            slot = match ready.wait(slot) {
                                Ok(s) => s,
                                Err(_) => return,
                            };
                        }
                    };
                    let result = job.run();
                    if let Ok(mut slot) = lock.lock() {
                        slot.running = None;
                    }
                    if send.send(result).is_err() {
                        return;
                    }
                }
            })
            .expect("the flight worker thread starts");
        Worker {
            slot,
            results,
            outstanding: std::cell::Cell::new(0),
        }
    }

    /// Hands over a job. A flight of the screen drops the flights and previews still waiting
    /// (they are of a state left behind); a preview drops the previews waiting; a job that goes
    /// before the one running stops that one, if it can be stopped.
    pub fn submit(&self, job: Job) {
        let (lock, ready) = &*self.slot;
        if let Ok(mut slot) = lock.lock() {
            let before = slot.jobs.len();
            let p = priority(&job);
            if let Some((q, Some(cancel))) = &slot.running
                && p < *q
            {
                cancel.store(true, Ordering::Relaxed);
            }
            slot.jobs.retain(|j| {
                let q = priority(j);
                !(q == p || (p == 0 && q >= 2))
            });
            let dropped = before - slot.jobs.len();
            slot.jobs.push(job);
            self.outstanding
                .set(self.outstanding.get() + 1 - dropped.min(self.outstanding.get() + 1));
            ready.notify_one();
        }
    }

    /// A finished job's result, if one is there.
    pub fn try_result(&self) -> Option<JobResult> {
        match self.results.try_recv() {
            Ok(r) => {
                self.outstanding
                    .set(self.outstanding.get().saturating_sub(1));
                Some(r)
            }
            Err(TryRecvError::Empty | TryRecvError::Disconnected) => None,
        }
    }

    /// Whether a job is waiting or being flown.
    pub fn busy(&self) -> bool {
        self.outstanding.get() > 0
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        let (lock, ready) = &*self.slot;
        if let Ok(mut slot) = lock.lock() {
            slot.closed = true;
            ready.notify_one();
        }
    }
}

#[cfg(test)]
mod tests {
    use std::time::{Duration, Instant};

    use super::*;
    use crate::study::batch::BatchError;
    use crate::tui::app::{App, BatchOutcome, Message};

    /// The jobs `app` hands out until one of the kind `want`.
    fn job_of(app: &mut App, want: fn(&JobKind) -> bool) -> Job {
        for _ in 0..10 {
            if let Some(job) = app.next_job().filter(|j| want(&j.kind)) {
                return job;
            }
        }
        panic!("no such job");
    }

    fn wait_result(w: &Worker) -> JobResult {
        let start = Instant::now();
        loop {
            if let Some(r) = w.try_result() {
                return r;
            }
            assert!(start.elapsed() < Duration::from_secs(60), "no result");
            std::thread::sleep(Duration::from_millis(1));
        }
    }

    /// A map and a search share a thread: a search handed over while a map is being flown stops
    /// the map (which comes back cancelled, to be asked for again), and is flown at once.
    #[test]
    fn a_search_stops_a_running_map_and_goes_first() {
        let mut app = App::sample();
        for m in [
            Message::SwitchPanel,
            Message::SwitchPanel,
            Message::TogglePreset,
        ] {
            app.update(m);
        }
        app.settle();
        app.hand_in_drawn();
        let map = job_of(&mut app, |k| matches!(k, JobKind::Map { .. }));
        app.update(Message::Find);
        let search = job_of(&mut app, |k| matches!(k, JobKind::Search { .. }));
        let w = Worker::start();
        w.submit(map);
        // Until the thread has taken the map.
        let start = Instant::now();
        while w.slot.0.lock().unwrap().running.is_none() {
            assert!(
                start.elapsed() < Duration::from_secs(10),
                "the map never started"
            );
            std::thread::sleep(Duration::from_micros(200));
        }
        w.submit(search);
        let first = wait_result(&w);
        assert!(
            matches!(first.kind, JobKind::Map { .. }),
            "{:?}",
            first.kind
        );
        assert!(
            matches!(
                first.batch,
                Some(BatchOutcome::Map(Err(BatchError::Cancelled { .. })))
            ),
            "the map gave way"
        );
        let second = wait_result(&w);
        assert!(matches!(second.kind, JobKind::Search { .. }));
        assert!(matches!(second.solution, Some(Ok(_))));
    }
}
