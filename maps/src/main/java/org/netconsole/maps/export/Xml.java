package org.netconsole.maps.export;

import java.io.IOException;
import java.io.OutputStream;
import java.util.Locale;
import javax.xml.stream.XMLOutputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamWriter;

/** Small helpers over the JDK's StAX writer, shared by GPX and KML. */
final class Xml {

    private Xml() {}

    private static XMLStreamWriter open(OutputStream out) throws IOException {
        try {
            XMLStreamWriter w = XMLOutputFactory.newFactory().createXMLStreamWriter(out, "UTF-8");
            w.writeStartDocument("UTF-8", "1.0");
            w.writeCharacters("\n");
            return w;
        } catch (XMLStreamException e) {
            throw new IOException("cannot start XML output: " + e.getMessage(), e);
        }
    }

    /** What writes one document's root element, everything in it included. */
    interface Body {
        void write(XMLStreamWriter w) throws XMLStreamException;
    }

    /**
     * One whole document: declaration, {@code body}, a final newline, flushed to {@code out}
     * (which stays open). {@code format} names the document in the error ("cannot write GPX: ...").
     */
    static void write(OutputStream out, String format, Body body) throws IOException {
        XMLStreamWriter w = open(out);
        try {
            body.write(w);
            w.writeCharacters("\n");
            w.writeEndDocument();
            w.flush();
            out.flush();
        } catch (XMLStreamException e) {
            throw new IOException("cannot write " + format + ": " + e.getMessage(), e);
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
