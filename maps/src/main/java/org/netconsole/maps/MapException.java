package org.netconsole.maps;

import java.io.IOException;

/** A map could not be loaded or saved; the message is one line meant for the operator. */
public class MapException extends IOException {

    public MapException(String message) {
        super(message);
    }

    public MapException(String message, Throwable cause) {
        super(message, cause);
    }
}
