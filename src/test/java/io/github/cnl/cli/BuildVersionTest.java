package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import javax.xml.parsers.DocumentBuilderFactory;
import org.junit.jupiter.api.Test;
import org.w3c.dom.Element;
import org.w3c.dom.Node;
import picocli.CommandLine;

/** {@code cnl --version} prints the version the pom gives the build. */
class BuildVersionTest {

    /** The project's own version in pom.xml (a direct child of the project element). */
    private static String pomVersion() throws Exception {
        Element project = DocumentBuilderFactory.newInstance().newDocumentBuilder()
                .parse(Path.of("pom.xml").toFile()).getDocumentElement();
        for (Node n = project.getFirstChild(); n != null; n = n.getNextSibling()) {
            if (n instanceof Element e && e.getTagName().equals("version")) {
                return e.getTextContent().strip();
            }
        }
        throw new AssertionError("pom.xml has no project version");
    }

    @Test
    void version_isThePomsVersion() throws Exception {
        String expected = pomVersion();
        assertFalse(expected.isEmpty());
        assertEquals(expected, BuildVersion.version().orElseThrow(() -> new AssertionError(
                BuildVersion.RESOURCE + " is missing or was not filtered by the build")));
    }

    @Test
    void versionOption_printsCnlAndTheVersion() throws Exception {
        CommandLine cl = CnlCommand.commandLine();
        StringWriter out = new StringWriter();
        cl.setOut(new PrintWriter(out));
        assertEquals(0, cl.execute("--version"));
        assertEquals("cnl " + pomVersion(), out.toString().strip());
    }
}
