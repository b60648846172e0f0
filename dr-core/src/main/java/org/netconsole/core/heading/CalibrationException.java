package org.netconsole.core.heading;

/** The data cannot calibrate the compass; the message says why in one line. */
public class CalibrationException extends RuntimeException {
    public CalibrationException(String message) {
        super(message);
    }
}
