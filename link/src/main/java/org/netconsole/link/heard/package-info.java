/**
 * What the Listener heard of the NavMote dump on the air (docs/LISTENER.md): per NetMote and per
 * (NavMote, session), the lines downloaded and acknowledged. No Swing; the compare builds on it.
 */
package org.netconsole.link.heard;
