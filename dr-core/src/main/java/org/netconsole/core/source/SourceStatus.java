package org.netconsole.core.source;

/** A change in a byte source's link, with a one-line human message. */
public record SourceStatus(State state, String message, long timeMicros) {
    public enum State {
        CONNECTING,
        CONNECTED,
        DISCONNECTED,
        RECONNECTING,
        ENDED,
        FAILED
    }
}
