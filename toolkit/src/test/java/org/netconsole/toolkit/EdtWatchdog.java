package org.netconsole.toolkit;

import java.awt.AWTEvent;
import java.awt.EventQueue;
import java.awt.Toolkit;
import java.awt.event.InvocationEvent;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.extension.AfterEachCallback;
import org.junit.jupiter.api.extension.BeforeEachCallback;
import org.junit.jupiter.api.extension.ExtensionContext;

/**
 * Fails a GUI test in which the event dispatch thread was blocked for more than {@link #LIMIT_MS}
 * (100 ms; {@code -Dedt.watchdog.ms=N} to change it) by one event: still waiting after the limit (on a
 * lock, a join, a sleep, or in native I/O such as a socket connect or a file write), or computing for
 * more than the limit in CPU time (not counting Swing's painting, whose speed the benchmarks measure).
 * Install it with {@code @ExtendWith(EdtWatchdog.class)} on every test
 * class that touches Swing.
 *
 * <p>How: an {@link EventQueue} pushed on the AWT queue times each busy period of the EDT, from the
 * moment it takes an event to the end of its dispatch or the moment it asks for the next one (a modal
 * dialog's nested loop asks for events too, so its waiting is not counted), in wall and CPU time; a sampler thread looks at the
 * EDT every 10 ms once a period has passed the limit and keeps the first stack that shows it waiting.
 * The failure names the event and that stack. A busy machine only delays a runnable EDT: that is
 * neither waiting nor CPU time, so it does not fail a test.
 *
 * <p>Building a window before it is shown is the one thing a test may exempt ({@link #exempt}): the
 * operator sees no window yet, so there is nothing to freeze.
 */
public final class EdtWatchdog implements BeforeEachCallback, AfterEachCallback {
    public static final long LIMIT_MS = Long.getLong("edt.watchdog.ms", 100);
    private static final ExtensionContext.Namespace NS = ExtensionContext.Namespace.create(EdtWatchdog.class);

    /**
     * One busy period over the limit: its wall and CPU time, the event, and where the EDT was waiting
     * (empty when it was computing).
     */
    public record Stall(long millis, long cpuMillis, String event, List<StackTraceElement> where) {
        @Override
        public String toString() {
            StringBuilder b = new StringBuilder("EDT blocked for ")
                    .append(millis)
                    .append(" ms (")
                    .append(cpuMillis)
                    .append(" ms CPU) by ")
                    .append(event);
            for (int i = 0; i < Math.min(where.size(), 90); i++) {
                b.append("\n\tat ").append(where.get(i));
            }
            return b.toString();
        }
    }

    /** An invocation on the EDT that the watchdog does not time (see {@link #exempt}). */
    private static final class Exempt extends InvocationEvent {
        final String reason;

        Exempt(String reason, Runnable r) {
            super(Toolkit.getDefaultToolkit(), r);
            this.reason = reason;
        }
    }

    /**
     * Runs {@code c} on the EDT without timing it, and waits for it; only for building a window before
     * it is shown ({@code reason} says what). Called off the EDT.
     */
    public static <T> T exempt(String reason, Callable<T> c) throws Exception {
        if (EventQueue.isDispatchThread()) {
            throw new IllegalStateException("exempt() is called off the EDT");
        }
        AtomicReference<T> result = new AtomicReference<>();
        AtomicReference<Exception> error = new AtomicReference<>();
        CountDownLatch done = new CountDownLatch(1);
        Toolkit.getDefaultToolkit().getSystemEventQueue().postEvent(new Exempt(reason, () -> {
            try {
                result.set(c.call());
            } catch (Exception e) {
                error.set(e);
            } finally {
                done.countDown();
            }
        }));
        if (!done.await(60, TimeUnit.SECONDS)) {
            throw new AssertionError("the EDT did not run '" + reason + "' within 60 s");
        }
        if (error.get() != null) {
            throw error.get();
        }
        return result.get();
    }

    /** The timing event queue, pushed once per test run and popped at its end. */
    static final class WatchedQueue extends EventQueue implements ExtensionContext.Store.CloseableResource {
        private final long limitNanos;
        private final List<Stall> stalls = new CopyOnWriteArrayList<>();
        private final Thread sampler;
        private final java.lang.management.ThreadMXBean cpu = java.lang.management.ManagementFactory.getThreadMXBean();
        private volatile long busySince; // 0 while the EDT waits for an event
        private long cpuSince; // EDT only
        private volatile AWTEvent current;
        private volatile Thread edt;
        private volatile boolean exempt;
        private volatile boolean idleSeen; // the EDT was seen waiting for events in another queue
        private volatile List<StackTraceElement> sampled; // the first stack that showed the EDT waiting
        private volatile List<StackTraceElement> first; // the first stack past the limit, whatever it did
        private volatile boolean closed;

        WatchedQueue(long limitMillis) {
            this.limitNanos = TimeUnit.MILLISECONDS.toNanos(limitMillis);
            sampler = new Thread(this::sample, "edt-watchdog");
            sampler.setDaemon(true);
        }

        static WatchedQueue install(long limitMillis) {
            WatchedQueue q = new WatchedQueue(limitMillis);
            Toolkit.getDefaultToolkit().getSystemEventQueue().push(q);
            q.sampler.start();
            return q;
        }

        @Override
        public AWTEvent getNextEvent() throws InterruptedException {
            endBusy();
            AWTEvent e = super.getNextEvent();
            edt = Thread.currentThread();
            cpuSince = cpu.getCurrentThreadCpuTime();
            busySince = System.nanoTime();
            return e;
        }

        @Override
        protected void dispatchEvent(AWTEvent e) {
            current = e;
            if (e instanceof Exempt) {
                exempt = true;
            }
            try {
                super.dispatchEvent(e);
            } finally {
                // ends here too: a queue pushed over this one (FlatLaf's, another watchdog's) takes the next events
                endBusy();
            }
        }

        private void endBusy() {
            long since = busySince;
            // a period begun on an EDT that has since ended (AWT shuts an idle EDT down) is not this thread's
            if (since != 0 && edt == Thread.currentThread()) {
                long d = System.nanoTime() - since;
                long c = cpu.getCurrentThreadCpuTime() - cpuSince;
                List<StackTraceElement> waited = sampled;
                List<StackTraceElement> busy = first;
                // painting is Swing's own work on the EDT: its speed is the benchmarks' (docs/PERFORMANCE.md)
                boolean paint = current instanceof java.awt.event.PaintEvent
                        || String.valueOf(current).contains("javax.swing.RepaintManager$ProcessingRunnable");
                if (d > limitNanos && !exempt && !idleSeen && (waited != null || c > limitNanos && !paint)) {
                    stalls.add(new Stall(
                            TimeUnit.NANOSECONDS.toMillis(d),
                            TimeUnit.NANOSECONDS.toMillis(c),
                            String.valueOf(current),
                            waited != null ? waited : busy != null ? busy : List.of()));
                }
            }
            busySince = 0;
            sampled = null;
            first = null;
            exempt = false;
            idleSeen = false;
        }

        /** On the sampler thread: the first stack that shows the EDT waiting once a busy period passes the limit. */
        private void sample() {
            while (!closed) {
                try {
                    Thread.sleep(10);
                } catch (InterruptedException e) {
                    return;
                }
                long since = busySince;
                Thread t = edt;
                if (since != 0 && t != null && sampled == null && System.nanoTime() - since > limitNanos) {
                    // state, stack and lock in one consistent snapshot
                    java.lang.management.ThreadInfo info = cpu.getThreadInfo(t.getId(), Integer.MAX_VALUE);
                    if (info != null && busySince == since) {
                        if (idle(info)) {
                            // a queue pushed over this one (FlatLaf's submenu helper does) takes the events
                            idleSeen = true;
                        }
                        if (first == null) {
                            first = List.of(info.getStackTrace());
                        }
                        if (waiting(info)) {
                            sampled = List.of(info.getStackTrace());
                        }
                    }
                }
            }
        }

        /**
         * Whether a sample shows the application making the EDT wait: in a sleep, join, wait, park or
         * future it called, in native I/O, or blocked on one of its own monitors. Not class loading (it
         * reads class files; the JVM holds a thread at a call site while another thread loads or
         * initialises the class), nor waits inside Java2D, fonts or AWT (AWT's lock, which the toolkit thread holds while it talks
         * to the X server; a font file another thread reads): a busy machine stretches those, and the
         * application cannot move them off the EDT.
         */
        private static boolean waiting(java.lang.management.ThreadInfo info) {
            StackTraceElement[] where = info.getStackTrace();
            if (where.length == 0) {
                return false;
            }
            Thread.State state = info.getThreadState();
            if (state == Thread.State.BLOCKED) {
                return info.getLockName() != null && info.getLockName().startsWith("org.netconsole.");
            }
            boolean io = state == Thread.State.RUNNABLE && nativeIo(where[0]);
            if (state == Thread.State.RUNNABLE && !io) {
                return false; // computing (or waiting for a core): the CPU time decides
            }
            boolean primitive = io;
            for (StackTraceElement e : where) {
                String c = e.getClassName();
                if (c.equals("javax.swing.AbstractButton") && e.getMethodName().equals("doClick")) {
                    return false; // Swing's own press feedback (68 ms at a menu accelerator), stretched by a busy
                    // machine
                }
                if (c.startsWith("org.netconsole.")) {
                    return primitive;
                }
                if (jvmOwn(c)) {
                    return false;
                }
                primitive |= c.equals("java.lang.Thread")
                        || c.equals("java.lang.Object")
                        || c.startsWith("java.util.concurrent.")
                        || c.startsWith("jdk.internal.misc.");
            }
            return false;
        }

        /** Java2D, fonts, AWT internals and class loading (which reads class files): the JVM's own waits. */
        private static boolean jvmOwn(String c) {
            return c.startsWith("sun.java2d.")
                    || c.startsWith("sun.font.")
                    || c.startsWith("sun.awt.")
                    || c.startsWith("jdk.internal.loader.")
                    || c.equals("java.lang.ClassLoader")
                    || c.startsWith("java.lang.invoke.")
                    || c.equals("java.util.ServiceLoader");
        }

        /** Waiting for the next event (in a queue pushed over this one, since this one's period is open). */
        private static boolean idle(java.lang.management.ThreadInfo info) {
            if (info.getThreadState() != Thread.State.WAITING && info.getThreadState() != Thread.State.TIMED_WAITING) {
                return false;
            }
            for (StackTraceElement e : info.getStackTrace()) {
                if (e.getClassName().startsWith("java.awt.")) {
                    return e.getClassName().equals("java.awt.EventQueue")
                            && e.getMethodName().equals("getNextEvent");
                }
            }
            return false;
        }

        private static boolean nativeIo(StackTraceElement top) {
            String c = top.getClassName();
            return top.isNativeMethod()
                    && (c.startsWith("java.io.")
                            || c.startsWith("java.net.")
                            || c.startsWith("sun.nio.")
                            || c.startsWith("java.nio.")
                            || c.startsWith("com.fazecast."));
        }

        /** The stalls since the last call. */
        List<Stall> drain() {
            List<Stall> s = List.copyOf(stalls);
            stalls.clear();
            return s;
        }

        @Override
        public void close() {
            closed = true;
            sampler.interrupt();
            pop();
        }
    }

    private static WatchedQueue queue(ExtensionContext context) {
        return context.getRoot()
                .getStore(NS)
                .getOrComputeIfAbsent(WatchedQueue.class, k -> WatchedQueue.install(LIMIT_MS), WatchedQueue.class);
    }

    @Override
    public void beforeEach(ExtensionContext context) {
        queue(context).drain();
    }

    @Override
    public void afterEach(ExtensionContext context) {
        WatchedQueue q = queue(context);
        // the EDT ends the busy period of the test's last event only when it asks for the next one
        CountDownLatch idle = new CountDownLatch(1);
        EventQueue.invokeLater(idle::countDown);
        try {
            if (!idle.await(30, TimeUnit.SECONDS)) {
                Thread t = q.edt;
                throw new AssertionError("the EDT is still busy 30 s after " + context.getDisplayName()
                        + (t == null ? "" : ": " + List.of(t.getStackTrace())));
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        List<Stall> stalls = q.drain();
        if (!stalls.isEmpty()) {
            StringBuilder b = new StringBuilder("the EDT was blocked for more than " + LIMIT_MS + " ms " + stalls.size()
                    + " time(s) in " + context.getDisplayName() + ":");
            for (Stall s : stalls) {
                b.append("\n").append(s);
            }
            throw new AssertionError(b.toString());
        }
    }
}
