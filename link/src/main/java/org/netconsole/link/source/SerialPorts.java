package org.netconsole.link.source;

import com.fazecast.jSerialComm.SerialPort;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/** The serial ports the system shows, with what the GUI's port picker needs to tell them apart. */
public final class SerialPorts {
    private SerialPorts() {}

    /**
     * One port.
     *
     * @param path        what to open, e.g. /dev/ttyUSB0 or COM3 (goes into serial@PATH:BAUD)
     * @param description the driver's or USB descriptor's name, e.g. "FT232R USB UART"
     * @param detail      USB vendor:product, serial number and location when known, else ""
     */
    public record PortInfo(String path, String description, String detail) {
        /** "/dev/ttyUSB0 - FT232R USB UART (0403:6001, serial A600xyz)", for a combo box. */
        public String label() {
            return path + " - " + description + (detail.isEmpty() ? "" : " (" + detail + ")");
        }
    }

    /**
     * The ports present now, sorted by path. Linux pseudo-terminals (socat) are not enumerated by
     * jSerialComm but open fine by path, so the picker should also accept a typed path.
     */
    public static List<PortInfo> list() {
        List<PortInfo> out = new ArrayList<>();
        for (SerialPort p : SerialPort.getCommPorts()) {
            String path = p.getSystemPortPath();
            String desc = p.getPortDescription();
            if (desc == null || desc.isBlank()) {
                desc = p.getDescriptivePortName();
            }
            List<String> detail = new ArrayList<>();
            if (p.getVendorID() >= 0 && p.getProductID() >= 0) {
                detail.add(String.format("%04x:%04x", p.getVendorID(), p.getProductID()));
            }
            String serial = p.getSerialNumber();
            if (serial != null && !serial.isBlank() && !serial.equalsIgnoreCase("unknown")) {
                detail.add("serial " + serial);
            }
            out.add(new PortInfo(path, desc == null ? "" : desc, String.join(", ", detail)));
        }
        out.sort(Comparator.comparing(PortInfo::path));
        return out;
    }
}
