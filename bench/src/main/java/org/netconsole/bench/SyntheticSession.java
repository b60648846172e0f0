package org.netconsole.bench;

import java.io.ByteArrayOutputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;

/**
 * A long NavMote session for speed measurements: extremum lines of a walk at 1.8 steps/s that
 * turns slowly, with lost lines, duplicates and a few standing pauses. The cost of the pipeline
 * does not depend on the gait's realism, only on the number and shape of the lines, so this
 * stays independent of the simulator (whose realism is for the accuracy benchmark).
 */
public final class SyntheticSession {
    private SyntheticSession() {}

    /** EXFIL messages for about {@code steps} steps, lineSeq wrapping as in the field. */
    public static List<Message.Exfil> exfil(int steps, double lossShare, double duplicateShare, long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        List<Line> lines = new ArrayList<>(2 * steps + 16);
        lines.add(new Line.Header(0, 0x8001, 3000, 0, 0, 0));
        double heading = 0;
        int tick = 30;
        for (int i = 0; i < steps; i++) {
            if (i % 2000 == 1999) {
                for (int k = 0; k < 40; k++) { // standing: noise extrema
                    tick += 2 + rnd.nextInt(3);
                    lines.add(sample(k % 2 == 0, tick, 9.80665 + (k % 2 == 0 ? 0.03 : -0.03), heading));
                }
            }
            heading += Math.toRadians(0.5 * Math.sin(i / 300.0));
            tick += 8;
            lines.add(sample(true, tick, 11.2 + 0.3 * rnd.nextGaussian(), heading));
            tick += 8;
            lines.add(sample(false, tick, 8.3 + 0.3 * rnd.nextGaussian(), heading));
        }
        List<Message.Exfil> out = new ArrayList<>(lines.size());
        for (int i = 0; i < lines.size(); i++) {
            if (i > 0 && rnd.nextDouble() < lossShare) {
                continue;
            }
            Message.Exfil x = new Message.Exfil(101 + i % 7, 0x8001, 1, 2, i & 0xFFFF, lines.get(i));
            out.add(x);
            if (rnd.nextDouble() < duplicateShare) {
                out.add(new Message.Exfil(102 + i % 5, 0x8001, 1, 3, i & 0xFFFF, lines.get(i)));
            }
        }
        return out;
    }

    private static Line sample(boolean max, int tick, double az, double heading) {
        int mg = (int) Math.round(az / 9.80665 * 1000);
        int mx = (int) Math.round(2000 * Math.cos(heading));
        int my = (int) Math.round(-2000 * Math.sin(heading));
        return new Line.Sample(max ? Line.SampleKind.MAX : Line.SampleKind.MIN, tick, 50, -30, mg, mx, my, 4500);
    }

    /** The messages as a TinyOS 1.x RelayMote capture. */
    public static byte[] capture(List<Message.Exfil> msgs) {
        ByteArrayOutputStream b = new ByteArrayOutputStream(msgs.size() * 40);
        for (Message m : msgs) {
            b.writeBytes(FrameEncoder.encode(Packet.tinyos1(m.am(), 0x007E, 0x7D, m.encodePayload())));
        }
        return b.toByteArray();
    }

    /** Writes a capture of about {@code lines} lines: {@code SyntheticSession FILE LINES}. */
    public static void main(String[] args) throws java.io.IOException {
        if (args.length != 2) {
            System.err.println("usage: SyntheticSession FILE LINES");
            System.exit(2);
        }
        int lines = Integer.parseInt(args[1]);
        byte[] cap = capture(exfil(lines / 2, 0.02, 0.05, 1));
        java.nio.file.Files.write(java.nio.file.Path.of(args[0]), cap);
        System.out.println(args[0] + ": " + cap.length + " bytes");
    }
}
