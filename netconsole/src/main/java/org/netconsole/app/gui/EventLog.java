package org.netconsole.app.gui;

import java.time.Clock;
import java.time.Instant;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;

/**
 * What happened, with times: every connect, disconnect, link state change, error and warning the
 * window showed, so a message that was replaced in the status bar can still be read (View > Event log).
 * Keeps the last {@value #CAPACITY}. No Swing; used on the EDT, listeners are called there.
 */
public final class EventLog {
    public static final int CAPACITY = 5000;

    public enum Level {
        INFO,
        WARNING,
        ERROR
    }

    /** One event; {@code text} is the line the status bar showed. */
    public record Event(Instant time, Level level, String text) {}

    private final Clock clock;
    private final ArrayDeque<Event> events = new ArrayDeque<>();
    private final List<Consumer<Event>> listeners = new ArrayList<>();

    public EventLog(Clock clock) {
        this.clock = clock;
    }

    public Event add(Level level, String text) {
        Event e = new Event(clock.instant(), level, text);
        events.addLast(e);
        while (events.size() > CAPACITY) {
            events.removeFirst();
        }
        for (Consumer<Event> l : List.copyOf(listeners)) {
            l.accept(e);
        }
        return e;
    }

    /** Oldest first. */
    public List<Event> events() {
        return List.copyOf(events);
    }

    /** The newest event, or null. */
    public Event last() {
        return events.peekLast();
    }

    /** {@code l} hears each new event, on the thread that added it (the EDT). */
    public void addListener(Consumer<Event> l) {
        listeners.add(l);
    }
}
