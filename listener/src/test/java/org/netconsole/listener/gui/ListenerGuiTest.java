package org.netconsole.listener.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

import com.formdev.flatlaf.FlatLightLaf;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.BooleanSupplier;
import javax.imageio.ImageIO;
import javax.swing.JTable;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.io.PacketInput;
import org.netconsole.listener.compare.Compare;
import org.netconsole.listener.compare.CompareReport;
import org.netconsole.listener.field.ProtocolField;
import org.netconsole.listener.map.Deployment;

/** Drives the Listener window under Xvfb and writes a screenshot of each view to target/screenshots/. */
class ListenerGuiTest {
    static final Path SHOTS = Path.of("target", "screenshots");

    @TempDir
    Path dir;

    private ListenerFrame frame;

    @AfterEach
    void close() throws Exception {
        if (frame != null) {
            SwingUtilities.invokeAndWait(() -> frame.dispose());
        }
    }

    static void waitFor(BooleanSupplier cond, long timeoutMs, String what) throws Exception {
        long end = System.currentTimeMillis() + timeoutMs;
        while (!cond.getAsBoolean()) {
            if (System.currentTimeMillis() > end) {
                throw new AssertionError("timed out waiting for " + what);
            }
            Thread.sleep(50);
        }
    }

    static <T> T onEdt(java.util.concurrent.Callable<T> c) throws Exception {
        AtomicReference<T> r = new AtomicReference<>();
        AtomicReference<Exception> ex = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            try {
                r.set(c.call());
            } catch (Exception e) {
                ex.set(e);
            }
        });
        if (ex.get() != null) {
            throw ex.get();
        }
        return r.get();
    }

    void shot(String name) throws Exception {
        Thread.sleep(400); // two refresh ticks
        Files.createDirectories(SHOTS);
        BufferedImage img = onEdt(() -> {
            BufferedImage i = new BufferedImage(frame.getWidth(), frame.getHeight(), BufferedImage.TYPE_INT_RGB);
            frame.getRootPane().paint(i.getGraphics());
            return i;
        });
        ImageIO.write(img, "png", SHOTS.resolve(name + ".png").toFile());
    }

    @Test
    void everyViewWithAFieldRecording() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "needs a display: run under xvfb-run -a");
        ProtocolField.Result f = ProtocolField.run(new ProtocolField.Params(7, 1500, 0, 0x8001, 2,
                List.of(101, 102, 203, 204, 305), 0.05, 0.05, 2, true, 30, 0.01, 0.01, 0.01, 0.01, 0.01, 3, false));
        Path l = Files.write(dir.resolve("listener.uart"), f.listenerCapture());
        Path r = Files.write(dir.resolve("capture.uart"), f.relayCapture());
        long expected = PacketInput.read(l, p -> { }).packets();
        Deployment dep = new Deployment(0, 0, 10, List.of(101, 102, 103, 201, 202, 203, 204, 301, 302, 303, 304, 305),
                null);
        SwingUtilities.invokeAndWait(() -> {
            FlatLightLaf.setup();
            frame = new ListenerFrame(dep, null, dir.resolve("rec"));
            frame.setSize(1280, 800);
            frame.setVisible(true);
            frame.connect("file:" + l);
        });
        waitFor(() -> frame.tracker().packets() == expected, 20_000, "the replay");
        shot("listener-packets");

        onEdt(() -> {
            frame.tabs().setSelectedIndex(1);
            return null;
        });
        shot("listener-sessions");
        JTable sessions = onEdt(() -> findTable(frame.tabs().getSelectedComponent()));
        assertThat(onEdt(sessions::getRowCount)).isEqualTo(1);
        assertThat(onEdt(() -> sessions.getValueAt(0, 0))).isEqualTo("0x8001");

        // click NetMote 203 on the map: the controls follow
        onEdt(() -> {
            frame.tabs().setSelectedIndex(2);
            return null;
        });
        Thread.sleep(300);
        NetMoteMap map = onEdt(() -> find(frame.tabs().getSelectedComponent(), NetMoteMap.class));
        Point p = onEdt(() -> locate(map, 203));
        onEdt(() -> {
            map.dispatchEvent(new MouseEvent(map, MouseEvent.MOUSE_PRESSED, System.currentTimeMillis(), 0, p.x, p.y, 1,
                    false, MouseEvent.BUTTON1));
            return null;
        });
        assertThat(onEdt(map::selected)).isEqualTo(203);
        shot("listener-netmotes");

        onEdt(() -> {
            frame.tabs().setSelectedIndex(3);
            frame.comparePanel().compare(l, r);
            return null;
        });
        CompareReport expect = Compare.standard().run(l, r);
        JTable compared = onEdt(() -> findTable(frame.comparePanel()));
        waitFor(() -> {
            try {
                return onEdt(compared::getRowCount) == 1;
            } catch (Exception e) {
                return false;
            }
        }, 20_000, "the compare");
        assertThat(onEdt(() -> compared.getValueAt(0, 4))).isEqualTo(expect.sessions().get(0).missingCount());
        assertThat(expect.sessions().get(0).missingCount()).isPositive();
        shot("listener-compare");
    }

    /** Where NetMote {@code id} is drawn: scan for the pixel that selects it. */
    static Point locate(NetMoteMap map, int id) {
        for (int y = 0; y < map.getHeight(); y += 3) {
            for (int x = 0; x < map.getWidth(); x += 3) {
                MouseEvent e = new MouseEvent(map, MouseEvent.MOUSE_MOVED, 0, 0, x, y, 0, false);
                String tip = map.getToolTipText(e);
                if (tip != null && tip.contains("NetMote " + id + "</b>")) {
                    return new Point(x, y);
                }
            }
        }
        throw new AssertionError("NetMote " + id + " is not on the map");
    }

    static JTable findTable(java.awt.Component c) {
        return find(c, JTable.class);
    }

    static <T> T find(java.awt.Component c, Class<T> type) {
        if (type.isInstance(c)) {
            return type.cast(c);
        }
        if (c instanceof java.awt.Container k) {
            for (java.awt.Component child : k.getComponents()) {
                T t = find(child, type);
                if (t != null) {
                    return t;
                }
            }
        }
        return null;
    }
}
