package io.github.cnl.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.ContextLearner;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.function.Function;
import javax.xml.parsers.DocumentBuilderFactory;
import org.apache.commons.math3.stat.regression.MillerUpdatingRegression;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.w3c.dom.Element;

/** Without JFreeChart on the class path every figure entry point says which artifact to add. */
class MissingJFreeChartTest {

    @TempDir
    Path dir;

    private static URL where(Class<?> c) {
        return c.getProtectionDomain().getCodeSource().getLocation();
    }

    /** The JFreeChart version the pom declares, read from pom.xml itself. */
    private static String pomJFreeChartVersion() throws Exception {
        Element project = DocumentBuilderFactory.newInstance().newDocumentBuilder()
                .parse(Path.of("pom.xml").toFile()).getDocumentElement();
        return ((Element) project.getElementsByTagName("properties").item(0))
                .getElementsByTagName("jfreechart.version").item(0).getTextContent().strip();
    }

    @Test
    void artifact_namesTheVersionOfThePom() throws Exception {
        assertEquals("org.jfree:jfreechart:" + pomJFreeChartVersion(), JFreeChartCheck.artifact());
    }

    @Test
    @SuppressWarnings("unchecked")
    void everyEntryPoint_withoutJFreeChart_throwsIllegalStateNamingTheArtifactAndVersion() throws Exception {
        URL[] path = {where(SweepFigure.class), where(NoJFreeChartProbe.class), where(ContextLearner.class),
            where(MillerUpdatingRegression.class)};
        try (URLClassLoader loader = new URLClassLoader(path, ClassLoader.getPlatformClassLoader())) {
            assertThrows(ClassNotFoundException.class, () -> Class.forName("org.jfree.chart.JFreeChart", false, loader));
            Function<Path, List<String>> probe = (Function<Path, List<String>>) loader
                    .loadClass(NoJFreeChartProbe.class.getName()).getConstructor().newInstance();
            List<String> outcomes = probe.apply(dir);
            assertEquals(7, outcomes.size());
            for (String outcome : outcomes) {
                assertTrue(outcome.startsWith("java.lang.IllegalStateException: figures need "
                        + JFreeChartCheck.artifact() + " on the class path"), outcomes.toString());
            }
        }
        try (var files = Files.list(dir)) {
            assertEquals(List.of(), files.toList(), "nothing was written");
        }
    }
}
