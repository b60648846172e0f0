package org.netconsole.maps.export;

import java.io.IOException;
import java.io.OutputStream;
import java.util.Locale;
import javax.xml.stream.XMLOutputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamWriter;

/** Small helpers over the JDK's StAX writer, shared by GPX and KML. */
final class Xml {

    private Xml() {
    }

    static XMLStreamWriter open(OutputStream out) throws IOException {
        try {
            XMLStreamWriter w = XMLOutputFactory.newFactory().createXMLStreamWriter(out, "UTF-8");
            w.writeStartDocument("UTF-8", "1.0");
            w.writeCharacters("\n");
            return w;
        } catch (XMLStreamException e) {
            throw new IOException("cannot start XML output: " + e.getMessage(), e);
        }
    }

    static void text(XMLStreamWriter w, String element, String text) throws XMLStreamException {
        w.writeStartElement(element);
        w.writeCharacters(text);
        w.writeEndElement();
    }

    /** Degrees with 8 decimals: 1.1 mm of latitude, well below dead-reckoning resolution. */
    static String deg(double d) {
        return String.format(Locale.ROOT, "%.8f", d);
    }

    static String num(double d, int decimals) {
        return String.format(Locale.ROOT, "%." + decimals + "f", d);
    }
}
