package org.netconsole.core.archfixture;

import org.netconsole.core.archfixture2.NeedsA;

/** One half of a package cycle on purpose: ArchitectureTest proves its rule catches it. */
public class NeedsB {
    public NeedsA b;
}
