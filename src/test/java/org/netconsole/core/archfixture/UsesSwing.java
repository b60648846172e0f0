package org.netconsole.core.archfixture;

/** Breaks dr-core's rules on purpose: ArchitectureTest proves its rules catch it. */
public class UsesSwing {
    public javax.swing.JPanel panel() {
        return new javax.swing.JPanel();
    }
}
