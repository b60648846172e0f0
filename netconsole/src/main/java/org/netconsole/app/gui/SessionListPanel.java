package org.netconsole.app.gui;

import com.formdev.flatlaf.util.UIScale;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.Font;
import java.util.List;
import java.util.function.Consumer;
import java.util.function.IntConsumer;
import java.util.function.Supplier;
import javax.swing.BorderFactory;
import javax.swing.BoxLayout;
import javax.swing.DefaultListModel;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.ListCellRenderer;
import javax.swing.ListSelectionModel;
import javax.swing.UIManager;
import javax.swing.border.Border;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.model.NodeInfo;
import org.netconsole.app.model.SessionSummary;
import org.netconsole.app.session.Format;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.link.dump.PacketSummaries;
import org.netconsole.toolkit.Palette;

/**
 * The left panel: what exists. NavMote sessions with the share of their lines received, and the
 * nodes with their hop count and health. EDT only; the listeners are called on the EDT when the
 * operator picks an entry (not when a snapshot moves the selection).
 */
final class SessionListPanel extends JPanel {
    private final DefaultListModel<SessionSummary> sessionItems = new DefaultListModel<>();
    private final JList<SessionSummary> sessions = new JList<>(sessionItems);
    private final DefaultListModel<NodeInfo> nodeItems = new DefaultListModel<>();
    private final JList<NodeInfo> nodes = new JList<>(nodeItems);
    private boolean syncing;

    /**
     * @param sessionPicked called on the EDT with the session the operator picked
     * @param nodePicked    called on the EDT with the node the operator picked
     */
    SessionListPanel(Supplier<Palette> palette, Consumer<SessionKey> sessionPicked, IntConsumer nodePicked) {
        setLayout(new BoxLayout(this, BoxLayout.Y_AXIS));
        add(sectionTitle("Sessions", 6));
        sessions.setName("sessions");
        sessions.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        sessions.setCellRenderer(new RowRenderer<SessionSummary>(new int[] {0, 0, 0}, (ss, cols, row) -> {
            cols[0].setText(
                    PacketSummaries.id(ss.key().navmote()) + " s" + ss.key().session() + "  ");
            cols[1].setText(Format.percent(ss.completeness()));
            cols[1].setFont(cols[1].getFont().deriveFont(Font.BOLD));
            cols[2].setText(ss.exfiltrating() ? "  \u25BC" : "");
            row.setToolTipText(ss.received() + " of " + ss.expected() + " lines"
                    + (ss.exfiltrating() ? ", exfiltration running" : ""));
        }));
        sessions.addListSelectionListener(e -> {
            if (!syncing && !e.getValueIsAdjusting() && sessions.getSelectedValue() != null) {
                sessionPicked.accept(sessions.getSelectedValue().key());
            }
        });
        JScrollPane ss = new JScrollPane(sessions);
        ss.setAlignmentX(0);
        ss.setPreferredSize(new Dimension(220, 160));
        add(ss);
        add(sectionTitle("Nodes", 8));
        nodes.setName("nodes");
        nodes.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        // fixed columns so the ids, hop counts and states line up
        nodes.setCellRenderer(new RowRenderer<NodeInfo>(new int[] {64, 52, 0}, (n, cols, row) -> {
            cols[0].setText((n.isRelay() ? "Relay " : "") + n.id());
            cols[1].setText(n.hops() >= 0 ? "hop " + n.hops() : "hop ?");
            cols[2].setText(n.stale() ? "stale" : "ok");
            if (n.stale() && !row.selected) {
                for (JLabel c : cols) {
                    c.setForeground(palette.get().stale());
                }
            }
        }));
        nodes.addListSelectionListener(e -> {
            if (!syncing && !e.getValueIsAdjusting() && nodes.getSelectedValue() != null) {
                nodePicked.accept(nodes.getSelectedValue().id());
            }
        });
        JScrollPane ns = new JScrollPane(nodes);
        ns.setAlignmentX(0);
        add(ns);
        setMinimumSize(new Dimension(160, 100));
    }

    /** The lists after a snapshot, with {@code selected} and {@code node} (-1: none) selected. */
    void update(ModelSnapshot s, SessionKey selected, int node) {
        syncing = true;
        try {
            SessionSummary selS = sessions.getSelectedValue();
            replaceItems(sessionItems, s.sessions());
            for (int i = 0; i < sessionItems.size(); i++) {
                if (sessionItems.get(i).key().equals(selected)
                        || selS != null && sessionItems.get(i).key().equals(selS.key())) {
                    sessions.setSelectedIndex(i);
                }
            }
            replaceItems(nodeItems, s.network().nodes());
            for (int i = 0; i < nodeItems.size(); i++) {
                if (nodeItems.get(i).id() == node) {
                    nodes.setSelectedIndex(i);
                }
            }
        } finally {
            syncing = false;
        }
    }

    /** Selects node {@code id} in the list (picked in the Network view). */
    void selectNode(int id) {
        syncing = true;
        try {
            nodes.clearSelection();
            for (int i = 0; i < nodeItems.size(); i++) {
                if (nodeItems.get(i).id() == id) {
                    nodes.setSelectedIndex(i);
                    nodes.ensureIndexIsVisible(i);
                }
            }
        } finally {
            syncing = false;
        }
    }

    private static <T> void replaceItems(DefaultListModel<T> m, List<T> items) {
        for (int i = 0; i < items.size(); i++) {
            if (i < m.size()) {
                if (!m.get(i).equals(items.get(i))) {
                    m.set(i, items.get(i));
                }
            } else {
                m.addElement(items.get(i));
            }
        }
        while (m.size() > items.size()) {
            m.remove(m.size() - 1);
        }
    }

    /** Fills one row's labels for a value; {@code row.selected} tells whether it is the selected row. */
    @FunctionalInterface
    private interface RowStyle<T> {
        void style(T value, JLabel[] cols, RowRenderer<T> row);
    }

    /**
     * A list row of plain labels in fixed-width columns (0: as wide as its text). Not an HTML label:
     * Swing parses an HTML cell on every paint and loads its DTD on the first one (over 100 ms of EDT).
     * Called on the EDT.
     */
    private static final class RowRenderer<T> extends JPanel implements ListCellRenderer<T> {
        private final JLabel[] cols;
        private final RowStyle<T> style;
        boolean selected;

        RowRenderer(int[] widths, RowStyle<T> style) {
            super(new FlowLayout(FlowLayout.LEFT, 0, 0));
            this.style = style;
            cols = new JLabel[widths.length];
            for (int i = 0; i < widths.length; i++) {
                int w = widths[i];
                cols[i] = w == 0
                        ? new JLabel()
                        : new JLabel() {
                            @Override
                            public Dimension getPreferredSize() {
                                return new Dimension(UIScale.scale(w), super.getPreferredSize().height);
                            }
                        };
                add(cols[i]);
            }
        }

        @Override
        public Component getListCellRendererComponent(
                JList<? extends T> list, T value, int index, boolean sel, boolean focus) {
            selected = sel;
            setBackground(sel ? list.getSelectionBackground() : list.getBackground());
            Border b = UIManager.getBorder(
                    sel && focus ? "List.focusSelectedCellHighlightBorder" : "List.cellNoFocusBorder");
            setBorder(b != null ? b : BorderFactory.createEmptyBorder(1, 6, 1, 6));
            for (JLabel c : cols) {
                c.setFont(list.getFont());
                c.setForeground(sel ? list.getSelectionForeground() : list.getForeground());
            }
            setToolTipText(null);
            style.style(value, cols, this);
            return this;
        }
    }

    /** A bold section title over a list. */
    private static JLabel sectionTitle(String text, int top) {
        JLabel l = new JLabel(text);
        l.putClientProperty("FlatLaf.styleClass", "h4");
        l.setBorder(BorderFactory.createEmptyBorder(top, 8, 2, 8));
        l.setAlignmentX(0);
        return l;
    }
}
