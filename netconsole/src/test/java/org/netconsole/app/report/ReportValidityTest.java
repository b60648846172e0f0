package org.netconsole.app.report;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import nu.validator.validation.SimpleDocumentValidator;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.cli.ReportFixture;
import org.xml.sax.ErrorHandler;
import org.xml.sax.InputSource;
import org.xml.sax.SAXParseException;

/**
 * The report is valid HTML5 (and its style sheet valid CSS) by the W3C's own conformance checker, the Nu
 * HTML Checker (vnu), run in-process on the file `process --report` wrote; the checker proves it can fail
 * on a page with the faults a hand-written report would have.
 */
class ReportValidityTest {
    @TempDir
    static Path dir;

    static SimpleDocumentValidator validator;
    static List<String> problems = new ArrayList<>();

    @BeforeAll
    static void checker() throws Exception {
        ErrorHandler h = new ErrorHandler() {
            @Override
            public void warning(SAXParseException e) {
                problems.add("warning line " + e.getLineNumber() + ": " + e.getMessage());
            }

            @Override
            public void error(SAXParseException e) {
                problems.add("error line " + e.getLineNumber() + ": " + e.getMessage());
            }

            @Override
            public void fatalError(SAXParseException e) {
                problems.add("fatal line " + e.getLineNumber() + ": " + e.getMessage());
            }
        };
        validator = new SimpleDocumentValidator();
        validator.setUpMainSchema("http://s.validator.nu/html5-rdfalite.rnc", h);
        validator.setUpValidatorAndParsers(h, false, false);
    }

    static List<String> check(byte[] html) throws Exception {
        problems.clear();
        InputSource in = new InputSource(new ByteArrayInputStream(html));
        in.setEncoding("UTF-8");
        validator.checkHtmlInputSource(in);
        return List.copyOf(problems);
    }

    @Test
    void theReportIsValidHtml5WithoutAWarning() throws Exception {
        Path[] reports = ReportFixture.reports(dir);
        for (Path r : reports) {
            assertThat(check(Files.readAllBytes(r)))
                    .as(r.getFileName().toString())
                    .isEmpty();
        }
    }

    @Test
    void theCheckerFindsWhatAHandWrittenReportGetsWrong() throws Exception {
        String bad = "<!DOCTYPE html><html><head><title>r</title><style>p { colour: red }</style></head><body>"
                + "<table><tr><td>1 m</td></table><img src=\"data:image/png;base64,AA==\"><p id=\"a\"></p>"
                + "<p id=\"a\"></p><center>x</center></body></html>";
        List<String> found = check(bad.getBytes(StandardCharsets.UTF_8));
        assertThat(String.join("\n", found))
                .contains("alt")
                .contains("Duplicate ID")
                .contains("center")
                .contains("colour")
                .contains("lang");
    }
}
