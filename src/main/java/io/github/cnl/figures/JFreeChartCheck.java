package io.github.cnl.figures;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.Properties;

/**
 * Turns the absence of JFreeChart, an optional dependency of cnl, into a clear error that names the
 * artifact and the version the build used ({@value #RESOURCE}, filled in by the build). Every entry
 * point of this package that draws calls {@link #require()} before any work, so a user without
 * JFreeChart gets that message rather than a {@link NoClassDefFoundError} from deep inside a chart.
 */
final class JFreeChartCheck {

    /** The resource, next to this class, that holds {@code artifact=group:artifact:version}. */
    static final String RESOURCE = "jfreechart.properties";

    private static final String ARTIFACT_WITHOUT_VERSION = "org.jfree:jfreechart";

    private JFreeChartCheck() {
    }

    /** @return the Maven coordinates to add, with the version the build used when known */
    static String artifact() {
        try (InputStream in = JFreeChartCheck.class.getResourceAsStream(RESOURCE)) {
            if (in == null) {
                return ARTIFACT_WITHOUT_VERSION;
            }
            Properties properties = new Properties();
            properties.load(in);
            String artifact = properties.getProperty("artifact", "").strip();
            return artifact.isEmpty() || artifact.contains("${") ? ARTIFACT_WITHOUT_VERSION : artifact;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + RESOURCE, e);
        }
    }

    /** @throws IllegalStateException naming the artifact to add if JFreeChart cannot be loaded */
    static void require() {
        try {
            Class.forName("org.jfree.chart.JFreeChart", false, JFreeChartCheck.class.getClassLoader());
        } catch (ClassNotFoundException | LinkageError e) {
            throw new IllegalStateException("figures need " + artifact() + " on the class path, an optional "
                    + "dependency of cnl: add it to your build (missing: " + e.getMessage() + ")", e);
        }
    }
}
