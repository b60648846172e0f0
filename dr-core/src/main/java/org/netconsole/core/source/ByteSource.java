package org.netconsole.core.source;

import java.io.IOException;

/**
 * Anything bytes of the RelayMote stream come from: a serial port, a SerialForwarder, a capture
 * replay (as in Contiki's CollectView). Consumers see only this, so live and replay take one path.
 */
public interface ByteSource extends AutoCloseable {

    /** How the operator would name it, e.g. {@code serial@/dev/ttyUSB0:57600} or {@code file:capture.uart}. */
    String describe();

    /** Starts delivering to {@code sink} on a thread the source owns; returns at once. */
    void start(ByteSink sink) throws IOException;

    /** Writes bytes towards the motes, where the source can (serial, SF with write allowed). */
    default void write(byte[] data) throws IOException {
        throw new IOException(describe() + " is read-only");
    }

    /** Stops the reader thread and releases the link; idempotent. */
    @Override
    void close();
}
