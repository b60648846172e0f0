package org.netconsole.bench;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;

/**
 * A RelayMote-like capture for the wire-layer benchmarks: mostly EXFIL lines, one TELEMETRY in
 * 20, a little line noise and one corrupted frame in 200, in one dialect or both. The TinyOS tools
 * read one dialect each, so the side-by-side runs use single-dialect captures.
 *
 * <pre>java -cp bench/target/benchmarks.jar org.netconsole.bench.WireCapture OUT MIB [tinyos1|tinyos2|mixed] [SEED]</pre>
 */
public final class WireCapture {
    private WireCapture() {}

    /** Which dialect the frames use. */
    public enum Mix {
        TINYOS1,
        TINYOS2,
        MIXED
    }

    public static void main(String[] args) throws IOException {
        if (args.length < 2) {
            System.err.println("usage: WireCapture OUT MIB [tinyos1|tinyos2|mixed] [SEED]");
            System.exit(2);
        }
        Mix mix = args.length > 2 ? Mix.valueOf(args[2].toUpperCase()) : Mix.TINYOS1;
        long seed = args.length > 3 ? Long.parseLong(args[3]) : 7;
        byte[] capture = capture((int) (Double.parseDouble(args[1]) * 1024 * 1024), seed, mix);
        Files.write(Path.of(args[0]), capture);
        System.err.println(
                args[0] + ": " + capture.length + " bytes, " + mix.name().toLowerCase());
    }

    public static byte[] capture(int size, long seed, Mix mix) {
        SplittableRandom rnd = new SplittableRandom(seed);
        ByteArrayOutputStream out = new ByteArrayOutputStream(size + 64);
        int seq = 0;
        while (out.size() < size) {
            Message m;
            if (rnd.nextInt(20) == 0) {
                m = new Message.Telemetry(
                        101 + rnd.nextInt(5),
                        0,
                        1,
                        0x0F,
                        seq & 0xFFFF,
                        seq * 100L,
                        100,
                        200,
                        2,
                        List.of(new Message.Neighbour(0, 200), new Message.Neighbour(0x8001, 90)));
            } else {
                Line l = new Line.Sample(
                        rnd.nextBoolean() ? Line.SampleKind.MAX : Line.SampleKind.MIN,
                        seq * 7,
                        rnd.nextInt(-300, 300),
                        rnd.nextInt(-300, 300),
                        1000 + rnd.nextInt(-400, 400),
                        rnd.nextInt(-2000, 2000),
                        rnd.nextInt(-2000, 2000),
                        rnd.nextInt(-5000, 5000));
                m = new Message.Exfil(101, 0x8001, 1, 2, seq & 0xFFFF, l);
            }
            seq++;
            boolean v2 = switch (mix) {
                case TINYOS1 -> false;
                case TINYOS2 -> true;
                case MIXED -> rnd.nextInt(4) == 0;
            };
            Packet p = v2
                    ? Packet.tinyos2(m.am(), 0, 101, Dialect.DEFAULT_GROUP, m.encodePayload())
                    : Packet.tinyos1(m.am(), 0, Dialect.DEFAULT_GROUP, m.encodePayload());
            byte[] f = FrameEncoder.encode(p);
            if (rnd.nextInt(200) == 0) {
                f[2 + rnd.nextInt(f.length - 3)] ^= 0x10; // a corrupted frame
            }
            out.writeBytes(f);
            if (rnd.nextInt(100) == 0) {
                byte[] noise = new byte[rnd.nextInt(1, 12)];
                rnd.nextBytes(noise);
                out.writeBytes(noise);
            }
        }
        return out.toByteArray();
    }
}
