package org.netconsole.app.gui;

import java.awt.Dimension;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.util.EnumMap;
import java.util.Map;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;

/**
 * The map-matching knobs: per knob a slider for feel, a spinner for the exact value, and a reset
 * to the computed default; Undo / Redo of knob edits (command objects, {@link KnobHistory}).
 * All methods run on the EDT; the listener is called on the EDT.
 */
public final class KnobPanel extends JPanel implements javax.swing.Scrollable {
    private static final int SLIDER_STEPS = 2000;

    /** Called on the EDT after every knob change (also undo/redo); {@code adjusting} while a slider is dragged. */
    public interface Listener {
        void onKnobs(Knobs knobs, boolean adjusting);
    }

    private final Map<Knobs.Knob, JSlider> sliders = new EnumMap<>(Knobs.Knob.class);
    private final Map<Knobs.Knob, JSpinner> spinners = new EnumMap<>(Knobs.Knob.class);
    private final Map<Knobs.Knob, double[]> ranges = new EnumMap<>(Knobs.Knob.class);
    private final JButton undo = new JButton("Undo");
    private final JButton redo = new JButton("Redo");
    private final JLabel note = new JLabel(" ");
    private KnobHistory history = new KnobHistory(new Knobs(0, 0, 0.55, 0, 0, 0, 0));
    private Knobs defaults = history.current();
    private Listener listener = (k, a) -> { };
    private boolean updating;

    public KnobPanel() {
        super(new GridBagLayout());
        setBorder(BorderFactory.createEmptyBorder(8, 10, 8, 10));
        GridBagConstraints c = new GridBagConstraints();
        c.insets = new Insets(2, 2, 2, 2);
        c.anchor = GridBagConstraints.WEST;
        c.gridx = 0;
        c.gridy = 0;
        c.gridwidth = 3;
        JLabel title = new JLabel("Map matching");
        title.putClientProperty("FlatLaf.styleClass", "h4");
        add(title, c);
        c.gridwidth = 1;
        for (Knobs.Knob k : Knobs.Knob.values()) {
            ranges.put(k, new double[] {k.min, k.max});
            c.gridy++;
            c.gridx = 0;
            c.fill = GridBagConstraints.NONE;
            add(new JLabel(k.label + (k.unit.isEmpty() ? "" : " (" + k.unit + ")")), c);
            c.gridx = 1;
            SpinnerNumberModel sm = new SpinnerNumberModel(k.min, k.min, k.max, k.step);
            JSpinner sp = new JSpinner(sm);
            JSpinner.NumberEditor ed = new JSpinner.NumberEditor(sp, k.step < 0.01 ? "0.000" : "0.0");
            ed.getTextField().setColumns(6);
            sp.setEditor(ed);
            sp.setName("spinner." + k.name());
            add(sp, c);
            c.gridx = 2;
            JButton reset = new JButton("\u21BA");
            reset.setToolTipText("Reset " + k.label + " to the computed default");
            reset.setName("reset." + k.name());
            reset.putClientProperty("JButton.buttonType", "toolBarButton");
            reset.addActionListener(e -> edit(k, defaults.get(k), false));
            add(reset, c);
            c.gridy++;
            c.gridx = 0;
            c.gridwidth = 3;
            c.fill = GridBagConstraints.HORIZONTAL;
            JSlider sl = new JSlider(0, SLIDER_STEPS, 0);
            sl.setName("slider." + k.name());
            add(sl, c);
            c.gridwidth = 1;
            sliders.put(k, sl);
            spinners.put(k, sp);
            sl.addChangeListener(e -> {
                if (!updating) {
                    double[] r = ranges.get(k);
                    double v = r[0] + (r[1] - r[0]) * sl.getValue() / SLIDER_STEPS;
                    v = Math.round(v / k.step) * k.step;
                    edit(k, v, sl.getValueIsAdjusting());
                }
            });
            sp.addChangeListener(e -> {
                if (!updating) {
                    edit(k, ((Number) sp.getValue()).doubleValue(), false);
                }
            });
        }
        c.gridy++;
        c.gridx = 0;
        c.gridwidth = 3;
        c.fill = GridBagConstraints.NONE;
        JPanel buttons = new JPanel();
        undo.setName("undo");
        redo.setName("redo");
        undo.addActionListener(e -> apply(history.undo()));
        redo.addActionListener(e -> apply(history.redo()));
        buttons.add(undo);
        buttons.add(redo);
        add(buttons, c);
        c.gridy++;
        c.fill = GridBagConstraints.HORIZONTAL;
        add(note, c);
        c.gridy++;
        c.weighty = 1;
        add(new JPanel(), c);
        refresh();
    }

    /** The panel is as wide as its scroll pane: sliders fill the width, only the height scrolls. */
    @Override
    public Dimension getPreferredScrollableViewportSize() {
        return getPreferredSize();
    }

    @Override
    public int getScrollableUnitIncrement(java.awt.Rectangle r, int orientation, int direction) {
        return 16;
    }

    @Override
    public int getScrollableBlockIncrement(java.awt.Rectangle r, int orientation, int direction) {
        return r.height;
    }

    @Override
    public boolean getScrollableTracksViewportWidth() {
        return true;
    }

    @Override
    public boolean getScrollableTracksViewportHeight() {
        return false;
    }

    public void setListener(Listener l) {
        listener = l;
    }

    /** Adds a button (or a row of them) under the knobs (Fit, Close loop, K from distance...). */
    public void addAction(JComponent b) {
        addRow(b, GridBagConstraints.NONE);
    }

    /** Adds a line of text under the actions, as wide as the panel (a readout that wraps). */
    public void addReadout(JLabel l) {
        addRow(l, GridBagConstraints.HORIZONTAL);
    }

    private void addRow(JComponent b, int fill) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridx = 0;
        c.gridy = 100 + getComponentCount();
        c.gridwidth = 3;
        c.anchor = GridBagConstraints.WEST;
        c.fill = fill;
        c.insets = new Insets(2, 2, 2, 2);
        add(b, c);
        revalidate();
    }

    public void setNote(String s) {
        note.setText(s);
    }

    /** A new session: its computed defaults, the saved values (or the defaults), no history. */
    public void load(Knobs computedDefaults, Knobs values) {
        history = new KnobHistory(values);
        setDefaults(computedDefaults, values);
    }

    /**
     * The same session grew (a live session's lines keep arriving): new computed defaults, the
     * operator's knobs and their undo history kept.
     */
    public void regrow(Knobs computedDefaults) {
        setDefaults(computedDefaults, history.current());
    }

    private void setDefaults(Knobs computedDefaults, Knobs values) {
        defaults = computedDefaults;
        // start point sliders span 500 m either side of the computed start
        ranges.put(Knobs.Knob.START_E, new double[] {computedDefaults.startEast() - 500, computedDefaults.startEast() + 500});
        ranges.put(Knobs.Knob.START_N, new double[] {computedDefaults.startNorth() - 500,
            computedDefaults.startNorth() + 500});
        updating = true; // changing a spinner's bounds fires its listener: not an edit
        try {
            for (Knobs.Knob k : new Knobs.Knob[] {Knobs.Knob.START_E, Knobs.Knob.START_N}) {
                double[] r = ranges.get(k);
                SpinnerNumberModel m = (SpinnerNumberModel) spinners.get(k).getModel();
                m.setMinimum(Math.min(r[0], ((Number) m.getValue()).doubleValue()));
                m.setMaximum(Math.max(r[1], ((Number) m.getValue()).doubleValue()));
                m.setValue(values.get(k));
                m.setMinimum(r[0]);
                m.setMaximum(r[1]);
            }
        } finally {
            updating = false;
        }
        refresh();
    }

    public Knobs knobs() {
        return history.current();
    }

    public Knobs defaults() {
        return defaults;
    }

    public KnobHistory history() {
        return history;
    }

    /** An edit from outside the panel (dragging the start marker); one drag merges into one undo step. */
    public void edit(Knobs.Knob k, double v, boolean adjusting) {
        double[] r = ranges.get(k);
        v = Math.max(r[0], Math.min(r[1], v));
        Knobs before = history.current();
        Knobs after = history.edit(k, v, adjusting);
        if (after != before || !adjusting) {
            refresh();
            listener.onKnobs(after, adjusting);
        }
    }

    /** Several knobs set as one undoable edit named {@code what} (a map-matching fit). */
    public void apply(String what, Knobs next) {
        Knobs clamped = next;
        for (Knobs.Knob k : Knobs.Knob.values()) {
            clamped = clamped.with(k, clamp(k, next.get(k)));
        }
        history.edit(what, clamped, false);
        refresh();
        listener.onKnobs(history.current(), false);
    }

    /** Several knobs at once (the start marker moves E and N together). */
    public void editStart(double east, double north, boolean adjusting) {
        Knobs before = history.current();
        Knobs next = before.with(Knobs.Knob.START_E, clamp(Knobs.Knob.START_E, east))
                .with(Knobs.Knob.START_N, clamp(Knobs.Knob.START_N, north));
        history.edit("start", next, adjusting);
        if (history.current() != before || !adjusting) {
            refresh();
            listener.onKnobs(history.current(), adjusting);
        }
    }

    private double clamp(Knobs.Knob k, double v) {
        double[] r = ranges.get(k);
        return Math.max(r[0], Math.min(r[1], v));
    }

    private void apply(Knobs k) {
        refresh();
        listener.onKnobs(k, false);
    }

    private void refresh() {
        updating = true;
        try {
            Knobs k = history.current();
            for (Knobs.Knob knob : Knobs.Knob.values()) {
                double[] r = ranges.get(knob);
                double v = k.get(knob);
                JSlider sl = sliders.get(knob);
                if (!sl.getValueIsAdjusting()) {
                    sl.setValue((int) Math.round((v - r[0]) / (r[1] - r[0]) * SLIDER_STEPS));
                }
                spinners.get(knob).setValue(Math.max(r[0], Math.min(r[1], v)));
            }
            undo.setEnabled(history.canUndo());
            redo.setEnabled(history.canRedo());
        } finally {
            updating = false;
        }
    }

    JSlider slider(Knobs.Knob k) {
        return sliders.get(k);
    }
}
