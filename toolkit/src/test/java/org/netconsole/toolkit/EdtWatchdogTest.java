package org.netconsole.toolkit;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.platform.engine.discovery.DiscoverySelectors.selectClass;

import java.util.List;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.platform.testkit.engine.EngineTestKit;
import org.junit.platform.testkit.engine.Event;
import org.junit.platform.testkit.engine.Events;

/**
 * The watchdog itself: test classes run inside this test (JUnit's test kit) that block the EDT, keep
 * it computing, or leave it alone. (Nested classes: surefire does not run them on their own.)
 */
class EdtWatchdogTest {

    /** Blocks the EDT in a sleep, as a synchronous connect or a join would. */
    @ExtendWith(EdtWatchdog.class)
    static class SleepsOnTheEdt {
        @Test
        void sleeps() throws Exception {
            SwingUtilities.invokeAndWait(() -> {
                try {
                    Thread.sleep(400);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            });
        }
    }

    /** Waits on the EDT for another thread, as Disconnect joined the reader. */
    @ExtendWith(EdtWatchdog.class)
    static class JoinsOnTheEdt {
        @Test
        void joins() throws Exception {
            Thread reader = new Thread(() -> {
                try {
                    Thread.sleep(400);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            });
            reader.start();
            SwingUtilities.invokeAndWait(() -> {
                try {
                    reader.join();
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            });
        }
    }

    /** Keeps the EDT computing for 0.4 s of CPU time, as work that belongs in a worker. */
    @ExtendWith(EdtWatchdog.class)
    static class ComputesOnTheEdt {
        @Test
        void computes() throws Exception {
            SwingUtilities.invokeAndWait(() -> {
                var bean = java.lang.management.ManagementFactory.getThreadMXBean();
                long until = bean.getCurrentThreadCpuTime() + 400_000_000L;
                double x = 0;
                while (bean.getCurrentThreadCpuTime() < until) {
                    x += Math.sqrt(x + 1);
                }
                assertThat(x).isPositive();
            });
        }
    }

    /** Short events, and a long one the test exempts (building a window before it is shown). */
    @ExtendWith(EdtWatchdog.class)
    static class LeavesTheEdtFree {
        @Test
        void shortEventsAndAnExemptBuild() throws Exception {
            for (int i = 0; i < 20; i++) {
                SwingUtilities.invokeAndWait(() -> {
                    try {
                        Thread.sleep(5);
                    } catch (InterruptedException e) {
                        Thread.currentThread().interrupt();
                    }
                });
            }
            // off the EDT the same sleep is fine
            Thread.sleep(300);
            EdtWatchdog.exempt("building a window", () -> {
                Thread.sleep(300);
                return null;
            });
        }
    }

    private static Events run(Class<?> c) {
        return EngineTestKit.engine("junit-jupiter")
                .selectors(selectClass(c))
                .execute()
                .testEvents();
    }

    private static String failure(Events e) {
        List<Event> failed = e.failed().list();
        assertThat(failed).hasSize(1);
        return failed.get(0)
                .getPayload(org.junit.platform.engine.TestExecutionResult.class)
                .orElseThrow()
                .getThrowable()
                .orElseThrow()
                .getMessage();
    }

    @Test
    void aTestThatSleepsOnTheEdtFailsAndTheFailureSaysWhere() {
        String m = failure(run(SleepsOnTheEdt.class));
        assertThat(m)
                .contains("the EDT was blocked for more than " + EdtWatchdog.LIMIT_MS + " ms")
                .contains("java.lang.Thread.sleep")
                .contains("EdtWatchdogTest$SleepsOnTheEdt");
    }

    @Test
    void aTestThatJoinsOnTheEdtFails() {
        assertThat(failure(run(JoinsOnTheEdt.class))).contains("java.lang.Thread.join");
    }

    @Test
    void aTestThatComputesOnTheEdtFails() {
        assertThat(failure(run(ComputesOnTheEdt.class))).containsPattern("ms \\(\\d{3,} ms CPU\\)");
    }

    @Test
    void shortEventsAndAnExemptBuildPass() {
        run(LeavesTheEdtFree.class)
                .assertStatistics(s -> s.started(1).succeeded(1).failed(0));
    }
}
