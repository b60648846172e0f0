package org.netconsole.app.gui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.Window;
import java.io.IOException;
import java.io.InputStream;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.JComboBox;
import javax.swing.JDialog;
import javax.swing.JEditorPane;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.event.HyperlinkEvent;
import javax.swing.text.html.HTMLDocument;
import javax.swing.text.html.HTMLEditorKit;
import org.commonmark.ext.gfm.tables.TablesExtension;
import org.commonmark.node.AbstractVisitor;
import org.commonmark.node.Image;
import org.commonmark.node.Node;
import org.commonmark.node.Text;
import org.commonmark.parser.Parser;
import org.commonmark.renderer.html.HtmlRenderer;

/**
 * Help > Documentation: the operator's guide (docs/GUI.md) and the README, bundled in the jar so they
 * are there on a field laptop with no network, rendered from their Markdown (commonmark). Pictures are
 * left out (their captions stay); web links open in the browser. A page is parsed and laid out off the
 * EDT. EDT only, apart from the worker.
 */
final class DocsWindow {
    /** The bundled pages: title and resource. */
    static final List<String[]> PAGES = List.of(
            new String[] {"Operator window (docs/GUI.md)", "docs/GUI.md"}, new String[] {"README", "docs/README.md"});

    private final Window owner;
    private final JEditorPane page = new JEditorPane();
    private final JComboBox<String> chooser = new JComboBox<>();
    private final JLabel state = new JLabel(" ");
    private JDialog dialog;
    private int shown = -1;

    DocsWindow(Window owner) {
        this.owner = owner;
        page.setName("docsPage");
        page.setEditable(false);
        page.setContentType("text/html");
        page.addHyperlinkListener(
                e -> { // EDT
                    if (e.getEventType() == HyperlinkEvent.EventType.ACTIVATED) {
                        follow(e.getDescription());
                    }
                });
        for (String[] p : PAGES) {
            chooser.addItem(p[0]);
        }
        chooser.addActionListener(e -> load(chooser.getSelectedIndex()));
    }

    void show() {
        if (dialog == null) {
            JPanel root = new JPanel(new BorderLayout());
            JPanel top = new JPanel(new FlowLayout(FlowLayout.LEFT, 8, 4));
            top.add(new JLabel("Page"));
            top.add(chooser);
            top.add(state);
            root.add(top, BorderLayout.NORTH);
            JScrollPane sp = new JScrollPane(page);
            sp.setBorder(BorderFactory.createEmptyBorder());
            root.add(sp, BorderLayout.CENTER);
            dialog = HelpMenu.closableDialog(owner, "NetConsole documentation", root, 980, 760);
        }
        if (shown < 0) {
            load(0);
        }
        dialog.setVisible(true);
        dialog.toFront();
    }

    /** A link: another bundled page, an anchor, or a web address for the browser. */
    private void follow(String href) {
        if (href == null) {
            return;
        }
        for (int i = 0; i < PAGES.size(); i++) {
            String file = PAGES.get(i)[1].substring(PAGES.get(i)[1].lastIndexOf('/') + 1);
            if (href.equals(file) || href.endsWith("/" + file)) {
                chooser.setSelectedIndex(i);
                return;
            }
        }
        if (href.startsWith("#")) {
            page.scrollToReference(href.substring(1));
        } else if (href.startsWith("http")
                && java.awt.Desktop.isDesktopSupported()
                && java.awt.Desktop.getDesktop().isSupported(java.awt.Desktop.Action.BROWSE)) {
            try {
                java.awt.Desktop.getDesktop().browse(java.net.URI.create(href));
            } catch (IOException | IllegalArgumentException e) {
                state.setText("cannot open " + href + ": " + e.getMessage());
            }
        } else {
            state.setText(href + " is not bundled: see the docs folder of the sources");
        }
    }

    private void load(int index) {
        if (index < 0 || index == shown) {
            return;
        }
        shown = index;
        state.setText("loading...");
        String resource = PAGES.get(index)[1];
        new BackgroundTask<HTMLDocument>("Loading the documentation", p -> document(resource))
                .onSuccess(d -> {
                    page.setDocument(d);
                    page.setCaretPosition(0);
                    state.setText(" ");
                })
                .onFailure(e -> state.setText("cannot show " + resource + ": " + e.getMessage()))
                .start(null);
    }

    /** The page as an HTML document, parsed off the EDT (a long page takes the HTML parser 100 ms and more). */
    static HTMLDocument document(String resource) throws IOException {
        String html = "<html><body style='font-family: sans-serif; margin: 12px 18px'>" + html(markdown(resource))
                + "</body></html>";
        HTMLEditorKit kit = new HTMLEditorKit();
        HTMLDocument d = (HTMLDocument) kit.createDefaultDocument();
        d.putProperty("IgnoreCharsetDirective", Boolean.TRUE);
        try {
            kit.read(new StringReader(html), d, 0);
        } catch (javax.swing.text.BadLocationException e) {
            throw new IOException(e);
        }
        return d;
    }

    static String markdown(String resource) throws IOException {
        try (InputStream in = DocsWindow.class.getResourceAsStream(resource)) {
            if (in == null) {
                throw new IOException(resource + " is not in this build");
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
    }

    /** Markdown to HTML, tables included; a picture becomes its caption in brackets. */
    static String html(String markdown) {
        var ext = List.of(TablesExtension.create());
        Node doc = Parser.builder().extensions(ext).build().parse(markdown);
        doc.accept(new AbstractVisitor() {
            @Override
            public void visit(Image image) {
                StringBuilder alt = new StringBuilder();
                for (Node n = image.getFirstChild(); n != null; n = n.getNext()) {
                    if (n instanceof Text t) {
                        alt.append(t.getLiteral());
                    }
                }
                image.insertAfter(new Text(alt.length() == 0 ? "" : "[picture: " + alt + "]"));
                image.unlink();
            }
        });
        return HtmlRenderer.builder().extensions(ext).build().render(doc);
    }

    JEditorPane page() {
        return page;
    }

    JDialog dialog() {
        return dialog;
    }
}
