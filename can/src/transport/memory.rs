//! In-memory CAN bus with virtual time: a small discrete-event simulator.
//!
//! Nodes ([`VirtualNode`], each a [`Transport`]) and simulated devices
//! ([`Device`], e.g. [`crate::sim::SimHand`]) share one virtual clock. Time
//! only moves inside `recv_until` (up to the next delivery, device wake-up or
//! the deadline) or through [`VirtualBus::advance`], so a test runs the same
//! way on every machine, however loaded.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Duration;

use super::{Transport, TransportError, TransportStats};
use crate::frame::CanFrame;

/// A simulated device on the bus, driven synchronously by the bus.
pub trait Device: Send {
    /// A frame sent by a node or another device, at virtual time `now`.
    /// Returns the frames it sends in reply (delivered after the bus latency).
    fn on_frame(&mut self, frame: &CanFrame, now: Duration) -> Vec<CanFrame>;

    /// When the device next wants to act on its own (periodic reports).
    fn next_wakeup(&self) -> Option<Duration>;

    /// Called at (or after) the time given by `next_wakeup`; returns the
    /// frames it sends.
    fn on_wakeup(&mut self, now: Duration) -> Vec<CanFrame>;
}

struct Pending {
    at: Duration,
    seq: u64,
    frame: CanFrame,
}

struct NodeState {
    queue: VecDeque<Pending>,
    stats: TransportStats,
    fail_sends: u32,
}

struct Inner {
    now: Duration,
    latency: Duration,
    seq: u64,
    nodes: Vec<NodeState>,
    devices: Vec<Box<dyn AnyDevice>>,
    log: Vec<(Duration, Sender, CanFrame)>,
}

/// Who put a frame on the bus (for [`VirtualBus::log`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sender {
    /// A node, by index.
    Node(usize),
    /// A device, by index.
    Device(usize),
    /// Injected by the test.
    Injected,
}

impl Inner {
    /// Deliver `frame` sent at `at` by `from` to every other node and device.
    fn broadcast(&mut self, from: Sender, frame: CanFrame, at: Duration) {
        let frame = frame.at(at);
        self.log.push((at, from, frame));
        let deliver = at + self.latency;
        for (i, n) in self.nodes.iter_mut().enumerate() {
            if from == Sender::Node(i) {
                continue;
            }
            self.seq += 1;
            let p = Pending {
                at: deliver,
                seq: self.seq,
                frame,
            };
            // Keep each queue sorted by (at, seq).
            let pos = n
                .queue
                .iter()
                .rposition(|q| (q.at, q.seq) <= (p.at, p.seq))
                .map_or(0, |i| i + 1);
            n.queue.insert(pos, p);
        }
        let mut replies = Vec::new();
        for (i, d) in self.devices.iter_mut().enumerate() {
            if from == Sender::Device(i) {
                continue;
            }
            for r in d.on_frame(&frame, deliver) {
                replies.push((i, r));
            }
        }
        for (i, r) in replies {
            self.broadcast(Sender::Device(i), r, deliver);
        }
    }

    /// Run device wake-ups due at or before `t`, in time order.
    fn run_devices_until(&mut self, t: Duration) {
        loop {
            let next = self
                .devices
                .iter()
                .enumerate()
                .filter_map(|(i, d)| d.next_wakeup().map(|w| (w, i)))
                .min();
            let Some((w, i)) = next else { return };
            if w > t {
                return;
            }
            self.now = self.now.max(w);
            let now = self.now;
            let out = match self.devices.get_mut(i) {
                Some(d) => d.on_wakeup(now),
                None => return,
            };
            for f in out {
                self.broadcast(Sender::Device(i), f, now);
            }
        }
    }
}

/// The shared bus. Cloning gives another handle to the same bus.
#[derive(Clone)]
pub struct VirtualBus {
    inner: Arc<Mutex<Inner>>,
}

impl std::fmt::Debug for VirtualBus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("VirtualBus")
    }
}

impl Default for VirtualBus {
    fn default() -> Self {
        Self::new(Duration::from_micros(100))
    }
}

impl VirtualBus {
    /// A bus on which every frame arrives `latency` after it was sent.
    pub fn new(latency: Duration) -> Self {
        Self {
            inner: Arc::new(Mutex::new(Inner {
                now: Duration::ZERO,
                latency,
                seq: 0,
                nodes: Vec::new(),
                devices: Vec::new(),
                log: Vec::new(),
            })),
        }
    }

    fn lock(&self) -> MutexGuard<'_, Inner> {
        // A panic while holding the lock leaves consistent data: keep going.
        self.inner.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// A new node (a [`Transport`]).
    pub fn node(&self) -> VirtualNode {
        let mut g = self.lock();
        g.nodes.push(NodeState {
            queue: VecDeque::new(),
            stats: TransportStats::default(),
            fail_sends: 0,
        });
        VirtualNode {
            bus: self.clone(),
            index: g.nodes.len() - 1,
        }
    }

    /// Attach a simulated device; returns its index.
    pub fn attach<T: Device + 'static>(&self, device: T) -> usize {
        let mut g = self.lock();
        g.devices.push(Box::new(device));
        g.devices.len() - 1
    }

    /// Run `f` on device `index`, if `T` is its type.
    pub fn with_device<T: Device + 'static, R>(
        &self,
        index: usize,
        f: impl FnOnce(&mut T) -> R,
    ) -> Option<R> {
        let mut g = self.lock();
        let d = g.devices.get_mut(index)?;
        let any: &mut dyn std::any::Any = d.as_mut();
        any.downcast_mut::<T>().map(f)
    }

    /// Put a frame on the bus at virtual time `at` (not before now) as if
    /// sent by an unknown node.
    pub fn inject(&self, at: Duration, frame: CanFrame) {
        let mut g = self.lock();
        let t = at.max(g.now);
        g.run_devices_until(t);
        g.broadcast(Sender::Injected, frame, t);
    }

    /// The virtual time.
    pub fn now(&self) -> Duration {
        self.lock().now
    }

    /// Move time forward by `d`, running devices.
    pub fn advance(&self, d: Duration) {
        let mut g = self.lock();
        let t = g.now + d;
        g.run_devices_until(t);
        g.now = t;
    }

    /// Every frame put on the bus so far, with its send time and sender.
    pub fn log(&self) -> Vec<(Duration, Sender, CanFrame)> {
        self.lock().log.clone()
    }

    /// Make the next `n` sends of node `index` fail (write-failure injection).
    pub fn fail_sends(&self, index: usize, n: u32) {
        if let Some(s) = self.lock().nodes.get_mut(index) {
            s.fail_sends = n;
        }
    }
}

/// Lets [`VirtualBus::with_device`] downcast boxed devices.
trait AnyDevice: Device + std::any::Any {}
impl<T: Device + std::any::Any> AnyDevice for T {}

/// One endpoint of a [`VirtualBus`].
#[derive(Debug)]
pub struct VirtualNode {
    bus: VirtualBus,
    index: usize,
}

impl VirtualNode {
    /// This node's index (for [`VirtualBus::fail_sends`] and the log).
    pub fn index(&self) -> usize {
        self.index
    }

    /// The bus.
    pub fn bus(&self) -> &VirtualBus {
        &self.bus
    }
}

impl Transport for VirtualNode {
    fn send(&mut self, frame: &CanFrame) -> Result<(), TransportError> {
        let mut g = self.bus.lock();
        let now = g.now;
        let node = g.nodes.get_mut(self.index).ok_or(TransportError::Closed)?;
        if node.fail_sends > 0 {
            node.fail_sends -= 1;
            return Err(TransportError::io(
                "virtual bus send",
                std::io::Error::other("injected write failure"),
            ));
        }
        node.stats.sent += 1;
        g.run_devices_until(now);
        g.broadcast(Sender::Node(self.index), *frame, now);
        Ok(())
    }

    fn recv_until(&mut self, deadline: Duration) -> Result<Option<CanFrame>, TransportError> {
        let mut g = self.bus.lock();
        loop {
            let head = g
                .nodes
                .get(self.index)
                .ok_or(TransportError::Closed)?
                .queue
                .front()
                .map(|p| p.at);
            let wake = g.devices.iter().filter_map(|d| d.next_wakeup()).min();
            let frame_due = head.filter(|&t| t <= deadline);
            let wake_due = wake.filter(|&t| t <= deadline);
            let take_frame = match (frame_due, wake_due) {
                (Some(f), Some(w)) => f < w,
                (Some(_), None) => true,
                _ => false,
            };
            if take_frame {
                let node = g.nodes.get_mut(self.index).ok_or(TransportError::Closed)?;
                let p = node.queue.pop_front().ok_or(TransportError::Closed)?;
                node.stats.received += 1;
                g.now = g.now.max(p.at);
                return Ok(Some(p.frame.at(p.at)));
            }
            match wake_due {
                Some(w) => g.run_devices_until(w),
                None => {
                    g.now = g.now.max(deadline);
                    return Ok(None);
                }
            }
        }
    }

    fn now(&self) -> Duration {
        self.bus.now()
    }

    fn stats(&self) -> TransportStats {
        self.bus
            .lock()
            .nodes
            .get(self.index)
            .map(|n| n.stats)
            .unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ms(x: u64) -> Duration {
        Duration::from_millis(x)
    }

    #[test]
    fn nodes_exchange_frames_in_virtual_time() {
        let bus = VirtualBus::new(ms(1));
        let mut a = bus.node();
        let mut b = bus.node();
        let f = CanFrame::new(0x100, &[]).unwrap();
        a.send(&f).unwrap();
        // a does not hear itself.
        assert_eq!(a.recv_until(ms(5)).unwrap(), None);
        assert_eq!(bus.now(), ms(5));
        // b got it 1 ms after it was sent (at t = 0).
        let got = b.recv_until(ms(10)).unwrap().unwrap();
        assert!(got.same_content(&f));
        assert_eq!(got.timestamp, ms(1));
        assert_eq!(b.recv_timeout(ms(2)).unwrap(), None);
        assert_eq!(bus.now(), ms(7));
        assert_eq!(a.stats().sent, 1);
        assert_eq!(b.stats().received, 1);
    }

    #[test]
    fn injected_frames_arrive_in_time_order_and_wait_for_deadline() {
        let bus = VirtualBus::new(Duration::ZERO);
        let mut n = bus.node();
        bus.inject(ms(20), CanFrame::new(2, &[]).unwrap());
        bus.inject(ms(10), CanFrame::new(1, &[]).unwrap());
        assert_eq!(n.recv_until(ms(5)).unwrap(), None);
        let f = n.recv_until(ms(100)).unwrap().unwrap();
        assert_eq!((f.id, f.timestamp), (1, ms(10)));
        assert_eq!(bus.now(), ms(10));
        assert_eq!(n.recv_until(ms(100)).unwrap().unwrap().id, 2);
        assert_eq!(n.flush().unwrap(), 0);
    }

    #[test]
    fn injected_write_failures() {
        let bus = VirtualBus::default();
        let mut n = bus.node();
        bus.fail_sends(n.index(), 1);
        let f = CanFrame::new(1, &[]).unwrap();
        assert!(n.send(&f).is_err());
        assert!(n.send(&f).is_ok());
        assert_eq!(bus.log().len(), 1);
    }

    struct Echo {
        ticks: Vec<Duration>,
    }
    impl Device for Echo {
        fn on_frame(&mut self, f: &CanFrame, _now: Duration) -> Vec<CanFrame> {
            vec![CanFrame { id: f.id + 1, ..*f }]
        }
        fn next_wakeup(&self) -> Option<Duration> {
            self.ticks.first().copied()
        }
        fn on_wakeup(&mut self, _now: Duration) -> Vec<CanFrame> {
            self.ticks.remove(0);
            vec![CanFrame::new(0x7F0, &[]).unwrap()]
        }
    }

    #[test]
    fn devices_reply_and_wake_up() {
        let bus = VirtualBus::new(ms(1));
        let mut n = bus.node();
        let d = bus.attach(Echo {
            ticks: vec![ms(3), ms(6)],
        });
        n.send(&CanFrame::new(0x10, &[9]).unwrap()).unwrap();
        let r = n.recv_until(ms(50)).unwrap().unwrap();
        // Device saw it at 1 ms, reply delivered at 2 ms.
        assert_eq!((r.id, r.data[0], r.timestamp), (0x11, 9, ms(2)));
        let t = n.recv_until(ms(50)).unwrap().unwrap();
        assert_eq!((t.id, t.timestamp), (0x7F0, ms(4)));
        let t = n.recv_until(ms(50)).unwrap().unwrap();
        assert_eq!((t.id, t.timestamp), (0x7F0, ms(7)));
        assert_eq!(n.recv_until(ms(50)).unwrap(), None);
        assert_eq!(
            bus.with_device::<Echo, usize>(d, |e| e.ticks.len()),
            Some(0)
        );
    }
}
