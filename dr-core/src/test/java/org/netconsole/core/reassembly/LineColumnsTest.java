package org.netconsole.core.reassembly;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.msg.Line;

/** A session's lines held as bytes read back as the lines that went in. */
class LineColumnsTest {
    @Test
    void linesComeBackEqual() {
        List<Line> in = new ArrayList<>();
        in.add(new Line.Header(0, 0x8001, 3000, -120, 450, 123456789L));
        for (int i = 1; i < 300; i++) {
            in.add(
                    i % 50 == 0
                            ? new Line.Event(i * 7, 1 + i % 2)
                            : new Line.Sample(
                                    i % 3 == 0
                                            ? Line.SampleKind.RAW
                                            : i % 2 == 0 ? Line.SampleKind.MAX : Line.SampleKind.MIN,
                                    i * 7,
                                    -i,
                                    i,
                                    1000 - i,
                                    32767,
                                    -32768,
                                    i * 100));
        }
        long[] seq = new long[in.size()];
        for (int i = 0; i < seq.length; i++) {
            seq[i] = i;
        }
        SessionLines s = new SessionLines(
                new SessionKey(0x8001, 1),
                in,
                seq,
                new ReassemblyReport(
                        new SessionKey(0x8001, 1), in.size(), in.size(), in.size(), 0, List.of(), 0, List.of()));
        assertThat(s.lines()).isInstanceOf(LineColumns.class).containsExactlyElementsOf(in);
        for (int i = 0; i < in.size(); i++) {
            assertThat(((LineColumns) s.lines()).tick(i)).isEqualTo(in.get(i).tick());
        }
        assertThat(LineColumns.copyOf(s.lines())).isSameAs(s.lines());
    }
}
