package org.netconsole.link;

import java.io.IOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;

/**
 * Why a file could not be read or written, in the operator's words, for the one-line errors of both jars: the
 * JDK's FileSystemException message is often only a path (ours, a temporary file's).
 */
public final class IoReason {
    private IoReason() {}

    /**
     * Reading a file named on the command line: "no such file", "permission denied", or the system's reason in
     * lower case, as the rest of the option's one-line error ("not a directory").
     */
    public static String of(IOException e) {
        return of(e, "no such file", true);
    }

    /**
     * Writing into a folder: a missing path there is the folder ("no such folder"); the system's reason as it
     * says it ("No space left on device"), as the recordings' gap lines keep it.
     */
    public static String ofWrite(IOException e) {
        return of(e, "no such folder", false);
    }

    private static String of(IOException e, String missing, boolean lowerCase) {
        if (e instanceof NoSuchFileException) {
            return missing;
        }
        if (e instanceof AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof FileSystemException f && f.getReason() != null) {
            return lowerCase ? f.getReason().toLowerCase(java.util.Locale.ROOT) : f.getReason();
        }
        String m = e.getMessage();
        return m == null || m.isBlank() ? e.getClass().getSimpleName() : m;
    }
}
