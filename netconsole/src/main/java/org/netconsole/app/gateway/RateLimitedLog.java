package org.netconsole.app.gateway;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;

/**
 * Lines of one kind (refused connections: too many clients, wrong version, not a SerialForwarder,
 * no handshake in time) at most once per interval each: a flood of them must not flood the log,
 * and one kind does not hide another. The lines held back are counted and told with the next one
 * of their kind, or by {@link #flush}. Any thread.
 */
final class RateLimitedLog {
    private final Consumer<String> log;
    private final long intervalNanos;
    private final Map<String, Kind> kinds = new LinkedHashMap<>();

    private static final class Kind {
        long lastNanos;
        long held;
        String lastHeld;
    }

    RateLimitedLog(Consumer<String> log, long interval, TimeUnit unit) {
        this.log = log;
        this.intervalNanos = unit.toNanos(interval);
    }

    synchronized void accept(String kind, String line) {
        long now = System.nanoTime();
        Kind k = kinds.get(kind);
        if (k == null || now - k.lastNanos >= intervalNanos) {
            String note = k != null && k.held > 0 ? " (and " + k.held + " more like it before)" : "";
            log.accept(line + note);
            if (k == null) {
                k = new Kind();
                kinds.put(kind, k);
            }
            k.lastNanos = now;
            k.held = 0;
        } else {
            k.held++;
            k.lastHeld = line;
        }
    }

    /** Tells the lines held back, for each kind whose interval since its last line has passed. */
    synchronized void flush() {
        long now = System.nanoTime();
        for (Kind k : kinds.values()) {
            if (k.held > 0 && now - k.lastNanos >= intervalNanos) {
                log.accept(k.held + " more like it in the last " + TimeUnit.NANOSECONDS.toSeconds(now - k.lastNanos)
                        + " s, the last: " + k.lastHeld);
                k.lastNanos = now;
                k.held = 0;
            }
        }
    }
}
