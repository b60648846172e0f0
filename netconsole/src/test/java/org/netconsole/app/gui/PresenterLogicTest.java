package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.app.model.LiveModel;
import org.netconsole.app.model.PacketRecord;
import org.netconsole.app.model.TestFrames;
import org.netconsole.core.msg.Message;
import org.netconsole.toolkit.Viewport;

/** The window's pure logic, without a display. */
class PresenterLogicTest {

    @Test
    void viewportFitsPansAndZoomsAboutThePointer() {
        Viewport v = Viewport.fit(new Rectangle2D.Double(0, 0, 100, 50), 1000, 600, 50);
        assertThat(v.scale()).isEqualTo(9.0); // (1000 - 100) / 100 < (600 - 100) / 50
        assertThat(v.toScreenX(50)).isEqualTo(500);
        assertThat(v.toScreenY(25)).isEqualTo(300);
        assertThat(v.toScreenY(50)).isLessThan(v.toScreenY(0)); // north is up
        Viewport z = v.zoomAt(200, 100, 2);
        Point2D before = v.toWorld(200, 100);
        Point2D after = z.toWorld(200, 100);
        assertThat(after.getX()).isCloseTo(before.getX(), org.assertj.core.data.Offset.offset(1e-9));
        assertThat(after.getY()).isCloseTo(before.getY(), org.assertj.core.data.Offset.offset(1e-9));
        assertThat(v.pan(10, 0).toScreenX(50)).isEqualTo(510);
    }

    @Test
    void nodesArePlacedByTelemetryOrGridAndNavMotesBetweenTheirNetMotes() {
        LiveModel m = new LiveModel();
        byte[] a = TestFrames.frame(new Message.Telemetry(
                101,
                0,
                1,
                0x0F,
                1,
                0,
                100,
                100,
                0,
                List.of(new Message.Neighbour(0x8001, 255), new Message.Neighbour(102, 200))));
        byte[] b = TestFrames.frame(
                new Message.Telemetry(103, 0, 1, 0x0F, 1, 0, 100, 300, 0, List.of(new Message.Neighbour(0x8001, 85))));
        m.onBytes(a, 0, a.length, 1);
        m.onBytes(b, 0, b.length, 2);
        NetworkLayout l = new NetworkLayout(m.snapshot().network(), 10);
        assertThat(l.node(101)).isEqualTo(new Point2D.Double(10, 10));
        assertThat(l.node(102)).isEqualTo(new Point2D.Double(10, 20)); // grid: col 1, row 2, 10 m spacing
        assertThat(l.node(0)).isEqualTo(new Point2D.Double(0, 0));
        Point2D nav = l.navMote(0x8001);
        assertThat(nav.getX()).isEqualTo(10);
        assertThat(nav.getY()).isEqualTo(10 + 20 * 85.0 / 340); // quality-weighted: nearer the better link
    }

    @Test
    void packetFilterByTypeAndNode() {
        LiveModel m = new LiveModel();
        TestFrames f = new TestFrames();
        f.add(TestFrames.telemetry(101, 0, 1, 1, 0, List.of(new Message.Neighbour(0x8001, 9))));
        f.add(TestFrames.telemetry(202, 101, 2, 1, 0, List.of()));
        f.add(TestFrames.exfil(303, 0x8001, 1, 0, TestFrames.sample(2)));
        byte[] bytes = f.bytes();
        m.onBytes(bytes, 0, bytes.length, 1);
        List<PacketRecord> p = m.snapshot().packets();
        assertThat(p.stream().filter(new PacketFilter("TELEMETRY", -1)::test)).hasSize(2);
        assertThat(p.stream().filter(new PacketFilter(null, 101)::test)).hasSize(2); // its own + 202 names it parent
        assertThat(p.stream().filter(new PacketFilter(null, 0x8001)::test)).hasSize(2); // heard by 101 + its line
        assertThat(p.stream().filter(new PacketFilter("EXFIL", 303)::test)).hasSize(1);
        assertThat(PacketFilter.parseNode("0x8001")).isEqualTo(0x8001);
        assertThat(PacketFilter.parseNode(" ")).isEqualTo(-1);
        assertThatThrownBy(() -> PacketFilter.parseNode("70000")).hasMessageContaining("outside");
    }
}
