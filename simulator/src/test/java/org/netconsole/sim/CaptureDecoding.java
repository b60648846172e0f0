package org.netconsole.sim;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.MessageCodec;
import org.netconsole.core.wire.DecoderCounters;
import org.netconsole.core.wire.FrameDecoder;

/** Test helper: a capture decoded with dr-core's FrameDecoder and MessageCodec. */
record CaptureDecoding(List<Message> messages, DecoderCounters counters) {
    static CaptureDecoding of(byte[] capture) {
        List<Message> out = new ArrayList<>();
        FrameDecoder d = new FrameDecoder(f -> {
            if (f.hasPacket()) {
                out.add(MessageCodec.decode(f.packet()));
            }
        });
        // odd chunks, as a serial port delivers them
        for (int i = 0; i < capture.length; i += 37) {
            d.feed(capture, i, Math.min(37, capture.length - i), 0);
        }
        return new CaptureDecoding(out, d.counters());
    }

    <T extends Message> List<T> of(Class<T> type) {
        return messages.stream().filter(type::isInstance).map(type::cast).toList();
    }
}
