package org.netconsole.link.replay;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.link.dump.PacketInput;

/**
 * A JSON Lines dump as a timeline: each packet is framed again (the same bytes the RelayMote
 * sent, CRC included) and stamped with its recorded time, so a dump replays through the same
 * decoder as a live link. Packets without a recorded time follow the one before at line rate.
 */
public final class DumpTimeline implements Timeline {
    private final String name;
    private final List<byte[]> frames;
    private final long[] times;
    private final int maxChunk;
    private final long bytes;
    private final Path file;

    DumpTimeline(String name, List<ReceivedPacket> packets, int baud) {
        this(name, packets, baud, null);
    }

    private DumpTimeline(String name, List<ReceivedPacket> packets, int baud, Path file) {
        this.name = name;
        this.file = file;
        this.frames = new ArrayList<>(packets.size());
        this.times = new long[packets.size()];
        int max = 1;
        long total = 0;
        long prev = 0;
        for (int i = 0; i < packets.size(); i++) {
            ReceivedPacket p = packets.get(i);
            byte[] f = p.kind() == Frame.Kind.PACKET_ACK
                    ? FrameEncoder.encodeWithAck(p.packet(), p.token())
                    : FrameEncoder.encode(p.packet());
            frames.add(f);
            long t = p.timeMicros() != 0 ? p.timeMicros() : prev + CaptureTimeline.durationMicros(f.length, baud);
            t = Math.max(t, prev); // times never go back, even if the recording clock did
            times[i] = t;
            prev = t;
            max = Math.max(max, f.length);
            total += f.length;
        }
        this.maxChunk = max;
        this.bytes = total;
    }

    /** Reads a dump; {@code baud} only spaces packets that carry no time. */
    public static DumpTimeline read(Path file, int baud) throws IOException {
        List<ReceivedPacket> packets = new ArrayList<>();
        PacketInput.read(file, packets::add);
        return new DumpTimeline(file.getFileName().toString(), packets, baud, file);
    }

    @Override
    public java.util.Optional<Path> file() {
        return java.util.Optional.ofNullable(file);
    }

    @Override
    public String describe() {
        return "file:" + name + " (JSON Lines dump)";
    }

    @Override
    public int size() {
        return frames.size();
    }

    @Override
    public long timeMicros(int i) {
        return times[i];
    }

    @Override
    public int chunk(int i, byte[] buf) {
        byte[] f = frames.get(i);
        System.arraycopy(f, 0, buf, 0, f.length);
        return f.length;
    }

    @Override
    public int maxChunk() {
        return maxChunk;
    }

    @Override
    public long bytes() {
        return bytes;
    }
}
