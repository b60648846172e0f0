package org.netconsole.core.msg;

import java.util.function.Consumer;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.wire.DecoderCounters;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.FrameListener;
import org.netconsole.core.wire.PacketView;
import org.netconsole.core.wire.RawFrame;

/**
 * Bytes in, typed packets out: the one decode path that live sources and replays share.
 * Acks go to an optional ack consumer (for {@link org.netconsole.core.wire.AckingSender}).
 * Not thread-safe: called on the byte source's reader thread; listeners run on that thread.
 */
public final class PacketDecoder implements ByteSink {
    private final FrameDecoder frames;
    private long malformedMessages;
    private long unknownAm;

    public PacketDecoder(Consumer<ReceivedPacket> packets) {
        this(packets, f -> {}, null);
    }

    /**
     * @param packets  every valid packet, in stream order
     * @param acks     every ack frame
     * @param rejected every dropped frame candidate, and every good-CRC frame that is not a packet
     *                 ({@link FrameListener#onRawFrame}); may be null
     */
    public PacketDecoder(Consumer<ReceivedPacket> packets, Consumer<Frame> acks, FrameListener rejected) {
        FrameListener listener = new FrameListener() {
            @Override
            public void onFrame(Frame frame) {
                if (!frame.hasPacket()) {
                    acks.accept(frame);
                    return;
                }
                received(ReceivedPacket.of(frame));
            }

            @Override
            public void onPacket(PacketView packet) {
                received(ReceivedPacket.of(packet)); // no Frame record in between
            }

            private void received(ReceivedPacket p) {
                if (p.message() instanceof Message.Malformed) {
                    malformedMessages++;
                } else if (p.message() instanceof Message.Raw) {
                    unknownAm++;
                }
                packets.accept(p);
            }

            @Override
            public void onRejected(long offset, Rejection why) {
                if (rejected != null) {
                    rejected.onRejected(offset, why);
                }
            }

            @Override
            public void onRawFrame(RawFrame frame) {
                if (rejected != null) {
                    rejected.onRawFrame(frame);
                }
            }
        };
        this.frames = new FrameDecoder(listener);
    }

    @Override
    public void onBytes(byte[] data, int off, int len, long timeMicros) {
        frames.feed(data, off, len, timeMicros);
    }

    public DecoderCounters frameCounters() {
        return frames.counters();
    }

    /** Packets of a known AM type whose payload did not fit its layout. */
    public long malformedMessages() {
        return malformedMessages;
    }

    /** Packets of AM types this protocol does not define (kept as raw). */
    public long unknownAm() {
        return unknownAm;
    }
}
