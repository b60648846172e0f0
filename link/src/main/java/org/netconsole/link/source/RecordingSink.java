package org.netconsole.link.source;

import org.netconsole.core.msg.PacketDecoder;
import org.netconsole.core.source.ByteSink;
import org.netconsole.link.record.SessionRecorder;

/**
 * Feeds a {@link SessionRecorder} from a byte source: every byte to the capture, every packet it
 * decodes to the JSON Lines dump. For tools that have no model of their own (the gateway); called
 * on the source's reader thread.
 */
public final class RecordingSink implements ByteSink {
    private final SessionRecorder recorder;
    private final PacketDecoder decoder;

    public RecordingSink(SessionRecorder recorder) {
        this.recorder = recorder;
        this.decoder = new PacketDecoder(recorder::onPacket); // the shared decode path; acks are not recorded
    }

    @Override
    public void onBytes(byte[] data, int off, int len, long timeMicros) {
        recorder.onBytes(data, off, len, timeMicros);
        decoder.onBytes(data, off, len, timeMicros);
    }

    public SessionRecorder recorder() {
        return recorder;
    }
}
