package org.netconsole.core.archfixture2;

import org.netconsole.core.archfixture.NeedsB;

/** The other half of the package cycle (see NeedsB). */
public class NeedsA {
    public NeedsB a;
}
