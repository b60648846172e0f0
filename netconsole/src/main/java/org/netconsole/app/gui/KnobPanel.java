package org.netconsole.app.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.BorderFactory;
import javax.swing.InputMap;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.KeyStroke;
import javax.swing.SpinnerNumberModel;
import javax.swing.Timer;
import org.netconsole.app.session.Knobs;
import org.netconsole.app.session.SessionDocument;

/**
 * The map-matching knobs: per knob a slider for feel, a spinner for the exact value (typed, or stepped
 * with the arrow keys and the mouse wheel: 0.1 m, K 0.001, 0.1 uT, 0.1 deg a step, Shift or Page Up/Down
 * ten steps), and a reset to the computed default; above them the notice of knobs restored from an
 * earlier run and the warning badge of implausible values; Undo / Redo buttons (the window's actions,
 * shared with the Edit menu). A view of the {@link SessionDocument}: every edit goes to the document as
 * a command, and the panel shows what the document holds after each change. All methods run on the EDT.
 */
public final class KnobPanel extends JPanel implements javax.swing.Scrollable {
    /** Steps of arrow keys and wheel notches close to each other are one undo step. */
    private static final int GESTURE_END_MS = 600;
    /** Shift (or Page Up / Down): this many steps at once. */
    static final int COARSE = 10;

    private final SessionDocument doc;
    private final Map<Knobs.Knob, JSlider> sliders = new EnumMap<>(Knobs.Knob.class);
    private final Map<Knobs.Knob, JSpinner> spinners = new EnumMap<>(Knobs.Knob.class);
    private final WrapText note = new WrapText(230);
    private final JPanel restored = new JPanel(new BorderLayout(0, 4));
    private final WrapText restoredText = new WrapText(230);
    private final JButton useComputed = new JButton("Use computed values");
    private final WrapText warnings = new WrapText(230);
    private final JPanel warningBox = new JPanel(new BorderLayout());
    private final Timer gestureEnd;
    private Knobs.Knob nudged;
    private boolean updating;

    /** @param undo the window's Undo action, @param redo its Redo action (shown as buttons under the knobs) */
    public KnobPanel(SessionDocument doc, Action undo, Action redo) {
        super(new GridBagLayout());
        this.doc = doc;
        gestureEnd = new Timer(GESTURE_END_MS, e -> endNudge());
        gestureEnd.setRepeats(false);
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
        c.gridy++;
        c.fill = GridBagConstraints.HORIZONTAL;
        buildRestoredNotice();
        add(restored, c);
        c.gridy++;
        buildWarningBadge();
        add(warningBox, c);
        c.gridwidth = 1;
        for (Knobs.Knob k : Knobs.Knob.values()) {
            addKnob(k, c);
        }
        c.gridy++;
        c.gridx = 0;
        c.gridwidth = 3;
        c.fill = GridBagConstraints.HORIZONTAL;
        JPanel buttons = new JPanel(new WrapLayout(java.awt.FlowLayout.LEFT, 6, 2));
        buttons.add(UiAction.named(new JButton(undo), "undo"));
        buttons.add(UiAction.named(new JButton(redo), "redo"));
        add(buttons, c);
        c.gridy++;
        c.fill = GridBagConstraints.HORIZONTAL;
        note.setName("knobNote");
        add(note, c);
        c.gridy++;
        c.weighty = 1;
        add(new JPanel(), c);
        // called on the EDT after every change of the document
        doc.addListener((d, change) -> {
            if (change.aspect() == SessionDocument.Aspect.SESSION) {
                setStartBounds();
            }
            if (change.aspect() == SessionDocument.Aspect.SESSION || change.aspect() == SessionDocument.Aspect.KNOBS) {
                refresh();
            }
        });
        refresh();
    }

    private void addKnob(Knobs.Knob k, GridBagConstraints c) {
        c.gridy++;
        c.gridx = 0;
        c.fill = GridBagConstraints.NONE;
        JLabel label = new JLabel(k.label + (k.unit.isEmpty() ? "" : " (" + k.unit + ")"));
        label.setToolTipText(label.getText());
        add(label, c);
        c.gridx = 1;
        SpinnerNumberModel sm = new SpinnerNumberModel(k.min, k.min, k.max, k.step);
        JSpinner sp = new JSpinner(sm);
        JSpinner.NumberEditor ed = new JSpinner.NumberEditor(sp, "0." + "0".repeat(k.decimals));
        ed.getTextField().setColumns(6);
        ed.getTextField()
                .setToolTipText("<html>Type a value (Enter), or step it: arrow keys or the wheel " + stepText(k)
                        + ",<br>Shift or Page Up / Down ten times that</html>");
        sp.setEditor(ed);
        sp.setName("spinner." + k.name());
        label.setLabelFor(ed.getTextField());
        add(sp, c);
        c.gridx = 2;
        JButton reset = new JButton("\u21BA");
        reset.setToolTipText("Reset " + k.label + " to the computed default");
        reset.setName("reset." + k.name());
        reset.putClientProperty("JButton.buttonType", "toolBarButton");
        reset.addActionListener(e -> doc.editKnob(k, doc.defaults().get(k), false)); // EDT
        add(reset, c);
        c.gridy++;
        c.gridx = 0;
        c.gridwidth = 3;
        c.fill = GridBagConstraints.HORIZONTAL;
        JSlider sl = new JSlider(0, sliderSteps(k), 0);
        sl.setName("slider." + k.name());
        sl.setToolTipText("Drag, or arrow keys / wheel " + stepText(k) + " (Shift: ten times)");
        add(sl, c);
        c.gridwidth = 1;
        sliders.put(k, sl);
        spinners.put(k, sp);
        // both called on the EDT
        sl.addChangeListener(e -> {
            if (!updating) {
                double[] r = doc.sliderRange(k);
                double v = r[0] + (r[1] - r[0]) * sl.getValue() / sliderSteps(k);
                doc.editKnob(k, round(k, Math.round(v / k.step) * k.step), sl.getValueIsAdjusting());
            }
        });
        sp.addChangeListener(e -> {
            if (!updating) {
                doc.editKnob(k, ((Number) sp.getValue()).doubleValue(), false);
            }
        });
        fineControl(k, sl);
        fineControl(k, ed.getTextField());
        fineControl(k, sp);
    }

    private static String stepText(Knobs.Knob k) {
        return "step " + k.format(k.step).replaceAll("0+$", "") + (k.unit.isEmpty() ? "" : " " + k.unit);
    }

    /** Slider positions: one per step over the slider's span (10 000 for the start, 800 for K). */
    private static int sliderSteps(Knobs.Knob k) {
        double[] r = k == Knobs.Knob.START_E || k == Knobs.Knob.START_N
                ? new double[] {-500, 500}
                : new double[] {k.sliderMin, k.sliderMax};
        return (int) Math.round((r[1] - r[0]) / k.step);
    }

    /**
     * Arrow keys, Page Up / Down and the wheel on {@code c} step knob {@code k} by its step (Shift: ten), in
     * place of the component's own bindings (the slider's moved one slider unit, the spinner's had no Shift).
     */
    private void fineControl(Knobs.Knob k, JComponent c) {
        InputMap im = c.getInputMap(JComponent.WHEN_FOCUSED);
        Object[][] keys = {
            {KeyEvent.VK_UP, 1}, {KeyEvent.VK_RIGHT, 1}, {KeyEvent.VK_KP_UP, 1}, {KeyEvent.VK_KP_RIGHT, 1},
            {KeyEvent.VK_DOWN, -1}, {KeyEvent.VK_LEFT, -1}, {KeyEvent.VK_KP_DOWN, -1}, {KeyEvent.VK_KP_LEFT, -1},
            {KeyEvent.VK_PAGE_UP, COARSE}, {KeyEvent.VK_PAGE_DOWN, -COARSE}
        };
        for (Object[] key : keys) {
            int code = (Integer) key[0];
            int steps = (Integer) key[1];
            boolean horizontal = code == KeyEvent.VK_LEFT
                    || code == KeyEvent.VK_RIGHT
                    || code == KeyEvent.VK_KP_LEFT
                    || code == KeyEvent.VK_KP_RIGHT;
            if (horizontal && !(c instanceof JSlider)) {
                continue; // left / right move the caret in the spinner's text
            }
            im.put(KeyStroke.getKeyStroke(code, 0), "nudge" + steps);
            im.put(KeyStroke.getKeyStroke(code, InputEvent.SHIFT_DOWN_MASK), "nudge" + steps * COARSE);
            for (int s : new int[] {steps, steps * COARSE}) {
                c.getActionMap().put("nudge" + s, new AbstractAction() {
                    @Override
                    public void actionPerformed(ActionEvent e) {
                        nudge(k, s);
                    }
                });
            }
        }
        c.addMouseWheelListener(
                e -> { // EDT
                    int notches = -(int) Math.signum(e.getPreciseWheelRotation());
                    if (notches != 0) {
                        nudge(k, notches * (e.isShiftDown() ? COARSE : 1));
                    }
                    e.consume();
                });
    }

    /**
     * Moves knob {@code k} by {@code steps} of its step; a burst of them (key repeat, wheel notches) is one
     * undo step, closed {@value #GESTURE_END_MS} ms after the last.
     */
    void nudge(Knobs.Knob k, int steps) {
        if (nudged != null && nudged != k) {
            endNudge();
        }
        nudged = k;
        doc.editKnob(k, round(k, doc.knobs().get(k) + steps * k.step), true);
        gestureEnd.restart();
    }

    /** Closes the undo step of a burst of steps (the timer, or another knob nudged). */
    void endNudge() {
        gestureEnd.stop();
        if (nudged != null) {
            Knobs.Knob k = nudged;
            nudged = null;
            doc.editKnob(k, doc.knobs().get(k), false);
        }
    }

    /** {@code v} to the knob's shown decimals, so steps add up without binary fractions (0.5448, not ...0001). */
    private static double round(Knobs.Knob k, double v) {
        double f = Math.pow(10, k.decimals);
        return Math.round(v * f) / f;
    }

    private void buildRestoredNotice() {
        restored.setName("restoredNotice");
        restored.setOpaque(false);
        restored.setBorder(BorderFactory.createCompoundBorder(
                BorderFactory.createMatteBorder(0, 3, 0, 0, new Color(0x1F5FAD)),
                BorderFactory.createEmptyBorder(2, 6, 4, 2)));
        restoredText.setName("restoredText");
        restored.add(restoredText, BorderLayout.CENTER);
        useComputed.setName("useComputed");
        useComputed.setToolTipText("Set every knob to the value computed from this capture (undoable)");
        JPanel row = new JPanel(new java.awt.FlowLayout(java.awt.FlowLayout.LEFT, 0, 0));
        row.setOpaque(false);
        row.add(useComputed);
        restored.add(row, BorderLayout.SOUTH);
        restored.setVisible(false);
    }

    private void buildWarningBadge() {
        warningBox.setName("plausibilityBadge");
        warningBox.setOpaque(true);
        warnings.setName("plausibilityText");
        warningBox.add(warnings, BorderLayout.CENTER);
        warningBox.setVisible(false);
        styleBadge();
    }

    private void styleBadge() {
        boolean dark = com.formdev.flatlaf.FlatLaf.isLafDark();
        warningBox.setBackground(dark ? new Color(0x4A3A12) : new Color(0xFFF4D6));
        warningBox.setBorder(BorderFactory.createCompoundBorder(
                BorderFactory.createMatteBorder(0, 3, 0, 0, new Color(0xE0A000)),
                BorderFactory.createEmptyBorder(4, 6, 4, 4)));
    }

    @Override
    public void updateUI() {
        super.updateUI();
        if (warningBox != null) {
            styleBadge();
        }
    }

    /**
     * Shows "knobs restored from ..." with the Use computed values button running {@code useComputedValues};
     * {@code text} null hides the notice.
     */
    public void setRestored(String text, String tooltip, Runnable useComputedValues) {
        for (var l : useComputed.getActionListeners()) {
            useComputed.removeActionListener(l);
        }
        restored.setVisible(text != null);
        if (text != null) {
            restoredText.setText(text);
            restored.setToolTipText(tooltip);
            restoredText.setToolTipText(tooltip);
            useComputed.addActionListener(e -> useComputedValues.run()); // EDT
        }
        revalidate();
    }

    /** The warning badge: one line per implausible value (none hides it). */
    public void setWarnings(List<String> lines) {
        warningBox.setVisible(!lines.isEmpty());
        warnings.setText(lines.isEmpty() ? "" : "\u26A0 " + String.join("\n\u26A0 ", lines));
        warningBox.setToolTipText(lines.isEmpty() ? null : "Plausibility checks (docs/DEAD_RECKONING.md section 7)");
        revalidate();
    }

    /** The badge's text, "" when hidden. */
    String warningText() {
        return warningBox.isVisible() ? warnings.getText() : "";
    }

    /** The restored notice's text, null when hidden. */
    String restoredNotice() {
        return restored.isVisible() ? restoredText.getText() : null;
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

    /** Adds a row of buttons under the knobs (Fit and Close loop, Clear points); they wrap when narrow. */
    public void addActions(JComponent... buttons) {
        JPanel row = new JPanel(new WrapLayout(java.awt.FlowLayout.LEFT, 6, 2));
        for (JComponent b : buttons) {
            row.add(b);
        }
        addRow(row, GridBagConstraints.HORIZONTAL);
    }

    /** Adds a line of text under the actions, as wide as the panel (a readout that wraps). */
    public void addReadout(JComponent l) {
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
        revalidate();
    }

    String note() {
        return note.getText();
    }

    /** The start spinners span the document's ranges (500 m either side of the computed start). */
    private void setStartBounds() {
        updating = true; // changing a spinner's bounds fires its listener: not an edit
        try {
            for (Knobs.Knob k : new Knobs.Knob[] {Knobs.Knob.START_E, Knobs.Knob.START_N}) {
                double[] r = doc.range(k);
                SpinnerNumberModel m = (SpinnerNumberModel) spinners.get(k).getModel();
                m.setMinimum(Math.min(r[0], ((Number) m.getValue()).doubleValue()));
                m.setMaximum(Math.max(r[1], ((Number) m.getValue()).doubleValue()));
                m.setValue(doc.knobs().get(k));
                m.setMinimum(r[0]);
                m.setMaximum(r[1]);
            }
        } finally {
            updating = false;
        }
    }

    private void refresh() {
        updating = true;
        try {
            Knobs k = doc.knobs();
            for (Knobs.Knob knob : Knobs.Knob.values()) {
                double[] r = doc.range(knob);
                double[] sr = doc.sliderRange(knob);
                double v = k.get(knob);
                JSlider sl = sliders.get(knob);
                if (!sl.getValueIsAdjusting()) {
                    double at = Math.max(0, Math.min(1, (v - sr[0]) / (sr[1] - sr[0])));
                    sl.setValue((int) Math.round(at * sliderSteps(knob)));
                }
                spinners.get(knob).setValue(Math.max(r[0], Math.min(r[1], v)));
            }
        } finally {
            updating = false;
        }
    }

    JSlider slider(Knobs.Knob k) {
        return sliders.get(k);
    }

    JSpinner spinner(Knobs.Knob k) {
        return spinners.get(k);
    }

    /** What knob {@code k}'s spinner shows. */
    String shown(Knobs.Knob k) {
        return ((JSpinner.DefaultEditor) spinners.get(k).getEditor())
                .getTextField()
                .getText();
    }
}
