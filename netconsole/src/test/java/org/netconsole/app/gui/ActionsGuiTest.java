package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.awt.Point;
import java.awt.event.KeyEvent;
import java.awt.geom.Point2D;
import java.nio.file.Path;
import javax.swing.AbstractButton;
import javax.swing.JComponent;
import org.assertj.swing.core.MouseButton;
import org.assertj.swing.fixture.FrameFixture;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.session.SessionDocument;
import org.netconsole.toolkit.EdtWatchdog;

/**
 * The window's commands are shared Actions: the menu item, the button and the shortcut of one command
 * are one object (a toggle's button and check-box item follow its state by themselves), and undo /
 * redo reach every edit of the session document: control points placed, moved and removed on the
 * map, the map choice, the loop closure.
 */
@ExtendWith(EdtWatchdog.class)
class ActionsGuiTest {
    @TempDir
    Path dir;

    MainWindow w;
    FrameFixture f;

    @AfterEach
    void close() {
        if (f != null) {
            f.cleanUp();
        }
    }

    private AbstractButton button(String name) throws Exception {
        return onEdt(() -> (AbstractButton) find(name));
    }

    private java.awt.Component find(String name) {
        java.awt.Component c = MainWindowGuiTest.find(w, name);
        if (c == null) {
            c = MainWindowGuiTest.find(w.getJMenuBar(), name);
        }
        if (c == null) {
            for (int i = 0; i < w.getJMenuBar().getMenuCount() && c == null; i++) {
                for (java.awt.Component k : w.getJMenuBar().getMenu(i).getMenuComponents()) {
                    if (name.equals(k.getName())) {
                        c = k;
                    }
                }
            }
        }
        return c;
    }

    /** The shortcut Ctrl + {@code key}, typed as the operator types it. */
    private void ctrl(int key) {
        f.robot().pressKey(KeyEvent.VK_CONTROL);
        f.robot().pressAndReleaseKey(key);
        f.robot().releaseKey(KeyEvent.VK_CONTROL);
    }

    private void drag(JComponent canvas, Point2D from, Point2D to, MouseButton b) {
        f.robot().pressMouse(canvas, new Point((int) from.getX(), (int) from.getY()), b);
        f.robot().moveMouse(canvas, (int) ((from.getX() + to.getX()) / 2), (int) ((from.getY() + to.getY()) / 2));
        f.robot().moveMouse(canvas, (int) to.getX(), (int) to.getY());
        f.robot().releaseMouseButtons();
    }

    @Test
    void menuItemsButtonsAndShortcutsShareOneActionAndUndoReachesEveryEdit() throws Exception {
        GuiTestSupport.assumeDisplay();
        w = GuiTestSupport.open(dir, "actions", false, true);
        GuiTestSupport.demoToTheEnd(w);
        onEdt(() -> {
            w.tabs().setSelectedIndex(w.tabs().indexOfTab("Trajectory"));
            return null;
        });
        f = new FrameFixture(w);
        SessionDocument doc = w.document();
        // one Action behind the button and the menu item of each command
        assertThat(button("closeLoop").getAction())
                .isSameAs(button("closeLoopItem").getAction());
        assertThat(button("undo").getAction()).isSameAs(button("undoItem").getAction());
        assertThat(button("redo").getAction()).isSameAs(button("redoItem").getAction());
        assertThat(button("fit").getAction()).isSameAs(button("fitItem").getAction());
        // the toggle: the button closes the loop and the menu item shows it, with nobody keeping them in step
        f.toggleButton("closeLoop").click();
        await("the loop closed", () -> doc.knobs().loopClosed(), 5);
        assertThat(onEdt(() -> button("closeLoopItem").isSelected())).isTrue();
        // Ctrl+L (the shortcut) opens it again: both follow
        ctrl(KeyEvent.VK_L);
        await("the loop opened by Ctrl+L", () -> !doc.knobs().loopClosed(), 5);
        assertThat(onEdt(() -> button("closeLoop").isSelected())).isFalse();
        assertThat(onEdt(() -> button("closeLoopItem").isSelected())).isFalse();
        // Edit > Undo (the menu, not the button) takes the shortcut's edit back, and the toggle follows
        f.menuItemWithPath("Edit", "Undo").click();
        await("undo from the menu", () -> doc.knobs().loopClosed(), 5);
        assertThat(onEdt(() -> button("closeLoop").isSelected())).isTrue();
        f.menuItemWithPath("Edit", "Undo").click();
        await("the loop open again", () -> !doc.knobs().loopClosed(), 5);
        assertThat(onEdt(() -> button("undo").isEnabled())).isFalse(); // nothing left to undo: both greyed
        assertThat(onEdt(() -> button("undoItem").isEnabled())).isFalse();

        // control points: placed, moved and removed with the mouse; each is one undoable edit
        f.toggleButton("controlPointTool").click();
        JComponent canvas = onEdt(() -> w.trajectoryView().canvas());
        Point2D from = onEdt(() -> {
            var t = w.trajectoryView().trajectory();
            int i = t.count() / 3;
            return w.trajectoryView().screenOf(t.east()[i], t.north()[i]);
        });
        Point2D to = new Point2D.Double(from.getX() + 40, from.getY() - 30);
        drag(canvas, from, to, MouseButton.LEFT_BUTTON);
        await("a control point", () -> doc.controlPoints().size() == 1, 5);
        var placed = onEdt(() -> doc.controlPoints().get(0));
        Point2D cross = onEdt(() -> w.trajectoryView().screenOfControlPoint(0));
        GuiTestSupport.dragged(
                w,
                SessionDocument.Aspect.CONTROL_POINTS,
                () -> drag(
                        canvas,
                        cross,
                        new Point2D.Double(cross.getX() + 25, cross.getY() + 25),
                        MouseButton.LEFT_BUTTON));
        await("the point moved", () -> !doc.controlPoints().get(0).equals(placed), 5);
        var moved = onEdt(() -> doc.controlPoints().get(0));
        assertThat(moved.timeS()).isEqualTo(placed.timeS()); // moving keeps its time on the walk
        assertThat(moved.position().east() - placed.position().east()).isPositive();
        assertThat(doc.undoName()).isEqualTo("move control point"); // the whole drag: one edit
        Point2D movedCross = onEdt(() -> w.trajectoryView().screenOfControlPoint(0));
        f.robot()
                .click(
                        canvas,
                        new Point((int) movedCross.getX(), (int) movedCross.getY()),
                        MouseButton.RIGHT_BUTTON,
                        1);
        await("the point removed", () -> doc.controlPoints().isEmpty(), 5);
        assertThat(onEdt(() -> w.trajectoryView().controlPoints())).isEmpty();
        // Ctrl+Z three times: the removal, the move, the placing
        ctrl(KeyEvent.VK_Z);
        await("removal undone", () -> doc.controlPoints().size() == 1, 5);
        assertThat(onEdt(() -> doc.controlPoints().get(0))).isEqualTo(moved);
        assertThat(onEdt(() -> w.trajectoryView().controlPoints())).containsExactly(moved);
        ctrl(KeyEvent.VK_Z);
        await("move undone", () -> doc.controlPoints().get(0).equals(placed), 5);
        ctrl(KeyEvent.VK_Z);
        await("placing undone", () -> doc.controlPoints().isEmpty(), 5);
        ctrl(KeyEvent.VK_Y);
        await("placing redone", () -> doc.controlPoints().size() == 1, 5);

        // the map choice: View > Map > No map, undone brings the stadium back
        String stadium = onEdt(doc::mapId);
        assertThat(stadium).contains("stadium");
        f.menuItemWithPath("View", "Map", "No map").click();
        await("no map", () -> w.trajectoryView().map() == null && doc.mapId().isEmpty(), 5);
        f.menuItemWithPath("Edit", "Undo").click();
        await("the map back", () -> w.trajectoryView().map() != null, 5);
        assertThat(onEdt(doc::mapId)).isEqualTo(stadium);
        assertThat(onEdt(() -> w.trajectoryView().map().name())).containsIgnoringCase("stadium");
    }
}
