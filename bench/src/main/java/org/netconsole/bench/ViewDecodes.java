package org.netconsole.bench;

import org.netconsole.core.msg.Field;
import org.netconsole.core.msg.LineLayout;
import org.netconsole.core.msg.MessageType;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.FrameListener;
import org.netconsole.core.wire.PacketView;
import org.netconsole.link.dump.AsciiBuffer;
import org.netconsole.link.dump.DumpFormat;
import org.openjdk.jmh.infra.Blackhole;

/**
 * The decodes `decode` runs, with no record per packet: {@link #messages} frames each packet and
 * decodes its message by the layout table where the bytes lie (validity, then every field and line
 * value read), {@link #jsonLines} also writes its JSON Lines into a buffer that is emptied every
 * 256 KiB (as a block's would be written out).
 */
final class ViewDecodes {
    private ViewDecodes() {}

    /** Frames and table-decoded messages; returns the packets. */
    static long messages(byte[] capture, Blackhole bh) {
        FrameListener l = new FrameListener() {
            @Override
            public void onFrame(Frame frame) {}

            @Override
            public void onPacket(PacketView v) {
                MessageType t = MessageType.of(v.am());
                if (t == null) {
                    return;
                }
                byte[] b = v.bytes();
                int p = v.payloadStart();
                if (t.problem(b, p, v.payloadLength()) != null) {
                    bh.consume(t);
                    return;
                }
                long sum = 0;
                for (int i = 0, n = t.fields().count(); i < n; i++) {
                    sum += t.fields().get(i).read(b, p);
                }
                if (t.lineAt() >= 0) {
                    int at = p + t.lineAt();
                    LineLayout line = LineLayout.of(b[at]);
                    sum += LineLayout.TICK.read(b, at);
                    for (int i = 0, n = line.fields().count(); i < n; i++) {
                        sum += line.fields().get(i).read(b, at);
                    }
                } else if (t == MessageType.TELEMETRY) {
                    int count = (int) t.fields().get(t.fields().count() - 1).read(b, p);
                    for (int k = 0; k < count; k++) {
                        for (Field f : MessageType.NEIGHBOUR) {
                            sum += f.read(b, p + t.length() + MessageType.NEIGHBOUR_SIZE * k);
                        }
                    }
                }
                bh.consume(sum);
            }
        };
        FrameDecoder d = new FrameDecoder(l);
        d.feed(capture, 0, capture.length, 0);
        return d.counters().packets();
    }

    /** Frames and their JSON Lines (docs/DUMP_FORMAT.md), as `decode` writes them; returns the bytes written. */
    static long jsonLines(byte[] capture, AsciiBuffer out) {
        long[] written = {0};
        FrameListener l = new FrameListener() {
            @Override
            public void onFrame(Frame frame) {}

            @Override
            public void onPacket(PacketView v) {
                DumpFormat.LINES.packet(out, v);
                if (out.size() >= 1 << 18) {
                    written[0] += out.size();
                    out.reset();
                }
            }
        };
        new FrameDecoder(l).feed(capture, 0, capture.length, 0);
        written[0] += out.size();
        out.reset();
        return written[0];
    }
}
