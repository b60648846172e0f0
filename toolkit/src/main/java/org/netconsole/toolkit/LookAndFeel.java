package org.netconsole.toolkit;

import com.formdev.flatlaf.FlatDarkLaf;
import com.formdev.flatlaf.FlatLightLaf;
import java.awt.Font;
import javax.swing.UIManager;

/** The look both applications share: FlatLaf, light or dark (HiDPI-aware), one point larger than its default. */
public final class LookAndFeel {
    private LookAndFeel() {}

    /** Installs FlatLaf; call on the EDT before creating components. */
    public static void install(boolean dark) {
        if (dark) {
            FlatDarkLaf.setup();
        } else {
            FlatLightLaf.setup();
        }
        // a field laptop is read at arm's length: one point larger than the look and feel's own
        // default (taken from its defaults, so switching themes does not grow it again)
        Font f = UIManager.getLookAndFeelDefaults().getFont("defaultFont");
        if (f != null) {
            UIManager.put("defaultFont", f.deriveFont(f.getSize2D() + 1f));
        }
        UIManager.put("Table.showHorizontalLines", true);
        UIManager.put("TabbedPane.showTabSeparators", true);
    }
}
