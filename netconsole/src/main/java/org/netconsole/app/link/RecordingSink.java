package org.netconsole.app.link;

import org.netconsole.app.io.SessionRecorder;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.FrameListener;

/**
 * Feeds a {@link SessionRecorder} from a byte source: every byte to the capture, every packet it
 * decodes to the JSON Lines dump. For tools that have no model of their own (the gateway); called
 * on the source's reader thread.
 */
public final class RecordingSink implements ByteSink {
    private final SessionRecorder recorder;
    private final FrameDecoder decoder;

    public RecordingSink(SessionRecorder recorder) {
        this.recorder = recorder;
        this.decoder = new FrameDecoder(new FrameListener() {
            @Override
            public void onFrame(Frame frame) {
                if (frame.hasPacket()) {
                    recorder.onPacket(ReceivedPacket.of(frame));
                }
            }
        });
    }

    @Override
    public void onBytes(byte[] data, int off, int len, long timeMicros) {
        recorder.onBytes(data, off, len);
        decoder.feed(data, off, len, timeMicros);
    }

    public SessionRecorder recorder() {
        return recorder;
    }
}
