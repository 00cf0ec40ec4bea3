package io.github.cnl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.ContextLearner;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.io.StringWriter;
import java.lang.reflect.Method;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.tools.JavaCompiler;
import javax.tools.ToolProvider;
import javax.xml.parsers.DocumentBuilderFactory;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.w3c.dom.Element;
import org.w3c.dom.Node;

/**
 * The README's minimal project is the example consumer's, verbatim ({@code pom.xml} and
 * {@code QuickStart.java} of {@code experiments/example-consumer}), depends on this build's
 * version, compiles as pasted against the library's own classes, and works.
 */
class ReadmeExampleTest {

    private static final Path CONSUMER = Path.of("experiments", "example-consumer");
    private static final Path SOURCES = CONSUMER.resolve(Path.of("src", "main", "java", "io", "github", "cnl", "example"));

    @TempDir
    Path dir;

    /** The fenced block between two marker lines of the README, without its fence lines. */
    private static String block(String start, String end) throws IOException {
        List<String> lines = Files.readAllLines(Path.of("README.md"), StandardCharsets.UTF_8);
        int a = lines.indexOf(start);
        int b = lines.indexOf(end);
        assertTrue(a >= 0 && b > a + 2, "README.md has the markers " + start + " and " + end);
        assertTrue(lines.get(a + 1).startsWith("```") && lines.get(b - 1).equals("```"), "a fenced block in between");
        return String.join("\n", lines.subList(a + 2, b - 1));
    }

    private static String file(Path path) throws IOException {
        return Files.readString(path, StandardCharsets.UTF_8).stripTrailing();
    }

    /** The version of a pom's project (a direct child of the project element). */
    private static String childText(Element parent, String tag) {
        for (Node n = parent.getFirstChild(); n != null; n = n.getNextSibling()) {
            if (n instanceof Element e && e.getTagName().equals(tag)) {
                return e.getTextContent().strip();
            }
        }
        throw new AssertionError("no " + tag + " under " + parent.getTagName());
    }

    private static Element pom(Path file) throws Exception {
        return DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(file.toFile()).getDocumentElement();
    }

    @Test
    void readme_javaExample_isQuickStartVerbatim() throws IOException {
        assertEquals(file(SOURCES.resolve("QuickStart.java")), block("<!-- example:start -->", "<!-- example:end -->"));
    }

    @Test
    void readme_pom_isTheConsumersPom_andDependsOnThisVersion() throws Exception {
        assertEquals(file(CONSUMER.resolve("pom.xml")), block("<!-- pom:start -->", "<!-- pom:end -->"));
        Element root = pom(Path.of("pom.xml"));
        Element dependency = (Element) pom(CONSUMER.resolve("pom.xml")).getElementsByTagName("dependency").item(0);
        assertEquals(childText(root, "groupId") + ":" + childText(root, "artifactId") + ":" + childText(root, "version"),
                childText(dependency, "groupId") + ":" + childText(dependency, "artifactId") + ":"
                        + childText(dependency, "version"));
    }

    @Test
    void consumerClasses_compileAgainstTheLibraryAlone_andLearn() throws Exception {
        JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        URL library = ContextLearner.class.getProtectionDomain().getCodeSource().getLocation();
        StringWriter messages = new StringWriter();
        boolean compiled = javac.getTask(messages, null, null,
                List.of("--release", "17", "-Xlint:all", "-Werror", "-d", dir.toString(),
                        "-classpath", Path.of(library.toURI()).toString()),
                null, javac.getStandardFileManager(null, null, StandardCharsets.UTF_8).getJavaFileObjects(
                        SOURCES.resolve("QuickStart.java"), SOURCES.resolve("LearnAFunction.java"))).call();
        assertTrue(compiled, messages.toString());
        try (URLClassLoader loader = new URLClassLoader(new URL[] {dir.toUri().toURL()},
                ReadmeExampleTest.class.getClassLoader())) {
            String printed = run(loader.loadClass("io.github.cnl.example.QuickStart").getMethod("main", String[].class));
            Matcher m = Pattern.compile("f\\(0\\.3, 0\\.6\\) = ([\\d.]+); with x = 0\\.3 alone: y = ([\\d.]+), "
                    + "f = ([\\d.]+); (\\d+) contexts").matcher(printed);
            assertTrue(m.find(), printed);
            assertEquals(1.5, Double.parseDouble(m.group(1)), 0.1, "f(0.3, 0.6) = 0.3 + 2 * 0.6");
            assertEquals(0.3 + 2 * Double.parseDouble(m.group(2)), Double.parseDouble(m.group(3)), 0.1,
                    "the prediction at the completed vector follows f");
            Method measure = loader.loadClass("io.github.cnl.example.LearnAFunction").getDeclaredMethod("learnAndMeasure");
            measure.setAccessible(true);
            double meanError = (double) measure.invoke(null);
            assertTrue(meanError <= 0.05, "LearnAFunction's mean error " + meanError + " is within its bound ε");
        }
    }

    /** Runs a main method and returns what it printed. */
    private static String run(Method main) throws Exception {
        PrintStream original = System.out;
        ByteArrayOutputStream captured = new ByteArrayOutputStream();
        System.setOut(new PrintStream(captured, true, StandardCharsets.UTF_8));
        try {
            main.invoke(null, (Object) new String[0]);
        } finally {
            System.setOut(original);
        }
        return captured.toString(StandardCharsets.UTF_8);
    }
}
