package org.netconsole.core.archfixture;

import java.io.IOException;

/** Breaks dr-core's rules on purpose: ArchitectureTest proves its rules catch it. */
public class UsesFiles {
    public byte[] read(java.nio.file.Path p) throws IOException {
        try (java.io.FileInputStream in = new java.io.FileInputStream(p.toFile())) {
            return in.readAllBytes();
        }
    }

    public boolean exists(java.nio.file.Path p) {
        return java.nio.file.Files.exists(p);
    }

    public java.net.Socket socket() {
        return new java.net.Socket();
    }
}
