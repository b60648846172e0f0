package org.netconsole.maps.archfixture;

/** An AWT component in maps, on purpose: ArchitectureTest proves the Swing-free rule catches it. */
public class DrawsOnACanvas extends java.awt.Canvas {}
