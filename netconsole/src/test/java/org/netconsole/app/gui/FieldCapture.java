package org.netconsole.app.gui;

import java.io.ByteArrayOutputStream;
import java.util.ArrayList;
import java.util.List;
import org.netconsole.app.model.TestFrames;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;

/**
 * A small RelayMote byte stream for GUI tests, built with the real frame encoder: a 3 x 4 grid of
 * NetMotes reporting telemetry every 10 s towards the RelayMote, one NavMote heard by the nodes
 * near it, and one session's lines exfiltrated with a gap. Not a walk model: the simulator's
 * demo is the realistic data; this only exercises the views.
 */
final class FieldCapture {
    static final int NAV = 0x8001;

    private FieldCapture() {}

    static byte[] build(int rounds, int lostFrom, int lostTo) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        int seq = 0;
        int line = 0;
        for (int r = 0; r < rounds; r++) {
            for (int col = 1; col <= 3; col++) {
                for (int row = 1; row <= 4; row++) {
                    int id = 100 * col + row;
                    int parent = col == 1 ? 0 : 100 * (col - 1) + row;
                    List<Message.Neighbour> nb = new ArrayList<>();
                    nb.add(new Message.Neighbour(row < 4 ? id + 1 : id - 1, 160 + 20 * row));
                    // the NavMote walks along row 2..3 through the columns
                    int navCol = 1 + (r / 3) % 3;
                    if (col == navCol && (row == 2 || row == 3)) {
                        nb.add(new Message.Neighbour(NAV, row == 2 ? 200 : 120));
                    }
                    Message.Telemetry t = new Message.Telemetry(
                            id,
                            parent,
                            col,
                            0x0F,
                            seq++,
                            r * 10_000L,
                            col * 100,
                            row * 100,
                            r % 4 == 3 && col == 3 ? Message.Telemetry.FLAG_EXFILTRATING : 0,
                            nb);
                    out.writeBytes(TestFrames.frame(t));
                }
            }
            for (int k = 0; k < 12; k++, line++) {
                if (line >= lostFrom && line <= lostTo) {
                    continue;
                }
                Line l = line == 0
                        ? new Line.Header(0, NAV, 3000, 100, 200, 0)
                        : new Line.Sample(
                                line % 2 == 1 ? Line.SampleKind.MAX : Line.SampleKind.MIN,
                                line * 15,
                                0,
                                0,
                                line % 2 == 1 ? 1250 : 780,
                                2000,
                                0,
                                4000);
                out.writeBytes(TestFrames.frame(new Message.Exfil(301, NAV, 1, 3, line, l)));
            }
        }
        return out.toByteArray();
    }
}
