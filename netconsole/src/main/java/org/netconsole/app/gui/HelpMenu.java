package org.netconsole.app.gui;

import java.awt.BorderLayout;
import java.awt.Dialog;
import java.awt.FlowLayout;
import java.awt.Window;
import java.awt.event.KeyEvent;
import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTable;
import javax.swing.KeyStroke;
import org.netconsole.toolkit.ColumnTableModel.Column;
import org.netconsole.toolkit.ListTableModel;

/**
 * Help: Documentation (the bundled pages, F1), Keyboard shortcuts (read from the menus' own
 * accelerators, so the list cannot drift from them, and the gestures of the views), and About (the
 * version, Java, and every bundled library with its version and licence). EDT only.
 */
final class HelpMenu {
    /**
     * One bundled third-party library, as listed in {@code licences.tsv}: its version is the one the build
     * used (a shaded jar keeps neither the libraries' manifests nor, for all of them, their Maven properties).
     */
    record Library(String coordinates, String name, String version, String licence, String url, String javaPackage) {}

    /** One shortcut: the keys and what they do. */
    record Shortcut(String keys, String action) {}

    private final Window owner;
    private final JMenuBar bar;
    private final DocsWindow docs;
    private JDialog about;
    private JDialog shortcuts;

    HelpMenu(Window owner, JMenuBar bar) {
        this.owner = owner;
        this.bar = bar;
        this.docs = new DocsWindow(owner);
    }

    JMenu menu() {
        JMenu help = new JMenu("Help");
        help.setName("helpMenu");
        UiAction doc = UiAction.of("Documentation", docs::show).tip("The operator's guide and the README, bundled");
        doc.putValue(javax.swing.Action.ACCELERATOR_KEY, KeyStroke.getKeyStroke(KeyEvent.VK_F1, 0));
        help.add(UiAction.named(new JMenuItem(doc), "docsItem"));
        help.add(
                UiAction.named(new JMenuItem(UiAction.of("Keyboard shortcuts", this::showShortcuts)), "shortcutsItem"));
        help.addSeparator();
        help.add(UiAction.named(new JMenuItem(UiAction.of("About NetConsole", this::showAbout)), "aboutItem"));
        return help;
    }

    /** NetConsole's version from the build ("0.1.0-SNAPSHOT"). */
    static String version() {
        String v = org.netconsole.app.Version.number();
        return v.equals("unknown") ? "(development build)" : v;
    }

    /** The bundled libraries (licences.tsv). */
    static List<Library> libraries() {
        List<Library> out = new ArrayList<>();
        try (InputStream in = HelpMenu.class.getResourceAsStream("licences.tsv")) {
            if (in == null) {
                return out;
            }
            BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
            for (String line; (line = r.readLine()) != null; ) {
                if (!line.isBlank() && !line.startsWith("#")) {
                    String[] f = line.split("\t");
                    out.add(new Library(f[0], f[1], f[2], f[3], f[4], f[5]));
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out;
    }

    /** Every accelerator of the menus ("Ctrl+Z", "Edit > Undo"), then the views' gestures. */
    static List<Shortcut> shortcuts(JMenuBar bar) {
        List<Shortcut> out = new ArrayList<>();
        for (int i = 0; i < bar.getMenuCount(); i++) {
            collect(bar.getMenu(i), bar.getMenu(i).getText(), out);
        }
        out.add(new Shortcut(
                "Up / Down (Right / Left on a slider), wheel",
                "Map matching knob: one step (0.1 m, K 0.001, 0.1 µT, 0.1°)"));
        out.add(new Shortcut("Shift + the same, Page Up / Down", "Map matching knob: ten steps"));
        out.add(new Shortcut("Type a value, Enter", "Map matching knob: that value (undoable)"));
        out.add(new Shortcut("Drag S", "Trajectory: move the start"));
        out.add(new Shortcut("Drag (Control points on)", "Trajectory: from the walk to where it really was"));
        out.add(new Shortcut("Right-click a cross", "Trajectory: remove that control point"));
        out.add(new Shortcut("Drag / wheel / double-click", "Trajectory, Network: pan / zoom / fit"));
        out.add(new Shortcut("Click", "Trajectory, Plots: set the time cursor"));
        out.add(new Shortcut("Drag right / left", "Plots: zoom in / the whole session"));
        return out;
    }

    private static void collect(JMenu menu, String path, List<Shortcut> out) {
        for (int i = 0; i < menu.getItemCount(); i++) {
            JMenuItem item = menu.getItem(i);
            if (item instanceof JMenu sub) {
                collect(sub, path + " > " + sub.getText(), out);
            } else if (item != null && item.getAccelerator() != null) {
                out.add(new Shortcut(keys(item.getAccelerator()), path + " > " + item.getText()));
            }
        }
    }

    static String keys(KeyStroke k) {
        String mods = java.awt.event.InputEvent.getModifiersExText(k.getModifiers());
        String key = KeyEvent.getKeyText(k.getKeyCode());
        return mods.isEmpty() ? key : mods + "+" + key;
    }

    private void showShortcuts() {
        if (shortcuts == null) {
            ListTableModel<Shortcut> m =
                    ListTableModel.of(Column.text("Keys", Shortcut::keys), Column.text("Does", Shortcut::action));
            m.replace(shortcuts(bar));
            JTable t = new JTable(m);
            t.setName("shortcutTable");
            t.getColumnModel().getColumn(0).setPreferredWidth(280);
            t.getColumnModel().getColumn(1).setPreferredWidth(420);
            shortcuts = dialog("Keyboard shortcuts", new JScrollPane(t), 760, 420);
        }
        shortcuts.setVisible(true);
    }

    private void showAbout() {
        if (about == null) {
            JPanel top = new JPanel(new BorderLayout(0, 4));
            top.setBorder(BorderFactory.createEmptyBorder(12, 14, 8, 14));
            JLabel title = new JLabel("NetConsole " + version());
            title.setName("aboutVersion");
            title.putClientProperty("FlatLaf.styleClass", "h2");
            top.add(title, BorderLayout.NORTH);
            WrapText text = new WrapText(620);
            text.setText("The PC side of the NavMote pedestrian dead-reckoning system: decode, reassembly, "
                    + "dead reckoning, the operator window, the SerialForwarder gateway and the command line, in one "
                    + "jar.\nJava " + System.getProperty("java.version") + " (" + System.getProperty("java.vendor")
                    + ") on " + System.getProperty("os.name") + " " + System.getProperty("os.arch")
                    + ".\nBundled libraries and their licences:");
            top.add(text, BorderLayout.CENTER);
            ListTableModel<Library> m = ListTableModel.of(
                    Column.text("Library", Library::name),
                    Column.text("Version", Library::version),
                    Column.text("Licence", Library::licence),
                    Column.text("Home page", Library::url));
            m.replace(libraries());
            JTable t = new JTable(m);
            t.setName("licenceTable");
            int[] w = {200, 80, 250, 260};
            for (int i = 0; i < w.length; i++) {
                t.getColumnModel().getColumn(i).setPreferredWidth(w[i]);
            }
            JPanel root = new JPanel(new BorderLayout());
            root.add(top, BorderLayout.NORTH);
            JScrollPane sp = new JScrollPane(t);
            sp.setBorder(BorderFactory.createEmptyBorder(0, 14, 0, 14));
            root.add(sp, BorderLayout.CENTER);
            about = dialog("About NetConsole", root, 820, 470);
        }
        about.setVisible(true);
    }

    private JDialog dialog(String title, java.awt.Component content, int w, int h) {
        return closableDialog(owner, title, content, w, h);
    }

    /** A modeless dialog of {@code owner}: {@code content} above a Close button, w x h or less on a small screen. */
    static JDialog closableDialog(Window owner, String title, java.awt.Component content, int w, int h) {
        JDialog d = new JDialog(owner, title, Dialog.ModalityType.MODELESS);
        JPanel root = new JPanel(new BorderLayout());
        root.add(content, BorderLayout.CENTER);
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT, 8, 6));
        JButton close = new JButton("Close");
        close.addActionListener(e -> d.setVisible(false));
        buttons.add(close);
        root.add(buttons, BorderLayout.SOUTH);
        d.setContentPane(root);
        java.awt.Rectangle screen = owner.getGraphicsConfiguration().getBounds();
        d.setSize(Math.min(w, screen.width - 40), Math.min(h, screen.height - 80));
        d.setLocationRelativeTo(owner);
        return d;
    }

    JDialog about() {
        return about;
    }

    DocsWindow docs() {
        return docs;
    }
}
