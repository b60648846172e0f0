package org.netconsole.app.gui;

import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.util.function.Consumer;
import javax.swing.AbstractAction;
import javax.swing.AbstractButton;
import javax.swing.Action;
import javax.swing.KeyStroke;

/**
 * One command of the window as a {@link javax.swing.Action}: the menu item, the button and the
 * keyboard shortcut that run it share this object, so they share its name, tooltip, enabled state
 * and, for a toggle, its {@link Action#SELECTED_KEY} (a toggle button and a check-box menu item stay
 * in step by themselves). Created and run on the EDT.
 */
final class UiAction extends AbstractAction {
    private final Consumer<UiAction> body;

    private UiAction(String name, Consumer<UiAction> body) {
        super(name);
        this.body = body;
    }

    /** A command; {@code r} runs on the EDT. */
    static UiAction of(String name, Runnable r) {
        return new UiAction(name, a -> r.run());
    }

    /**
     * A toggle: {@code r} runs on the EDT with the state the operator asked for. The presenter sets the
     * state it really has afterwards with {@link #setSelected} (a refused toggle springs back).
     */
    static UiAction toggle(String name, Consumer<Boolean> r) {
        UiAction a = new UiAction(name, x -> r.accept(x.isSelected()));
        a.putValue(SELECTED_KEY, false);
        return a;
    }

    UiAction tip(String tooltip) {
        putValue(SHORT_DESCRIPTION, tooltip);
        return this;
    }

    /** Ctrl + {@code keyCode} (a {@link java.awt.event.KeyEvent} VK_ code) in the whole window. */
    UiAction ctrl(int keyCode) {
        putValue(ACCELERATOR_KEY, KeyStroke.getKeyStroke(keyCode, InputEvent.CTRL_DOWN_MASK));
        return this;
    }

    /** Ctrl + Shift + {@code keyCode} in the whole window. */
    UiAction ctrlShift(int keyCode) {
        putValue(
                ACCELERATOR_KEY,
                KeyStroke.getKeyStroke(keyCode, InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK));
        return this;
    }

    boolean isSelected() {
        return Boolean.TRUE.equals(getValue(SELECTED_KEY));
    }

    void setSelected(boolean on) {
        putValue(SELECTED_KEY, on);
    }

    void setName(String name) {
        putValue(NAME, name);
    }

    @Override
    public void actionPerformed(ActionEvent e) {
        body.accept(this);
    }

    /** {@code b} with the component name tests find it by. */
    static <B extends AbstractButton> B named(B b, String name) {
        b.setName(name);
        return b;
    }
}
