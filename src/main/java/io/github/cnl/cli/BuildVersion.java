package io.github.cnl.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.Optional;
import java.util.Properties;
import picocli.CommandLine;

/**
 * The version {@code cnl --version} prints: the project's version as the build wrote it into the
 * resource {@value #RESOURCE} (Maven's resource filtering, see the pom), so a packaged jar and a
 * test run both know it. Classes compiled without that filtering (an IDE's own build) say so.
 */
final class BuildVersion implements CommandLine.IVersionProvider {

    /** The resource, next to this class, that holds {@code version=...}. */
    static final String RESOURCE = "version.properties";

    /**
     * @return the project's version, e.g. {@code 0.1.0-SNAPSHOT}, or empty if the resource is
     *     missing or was not filtered
     */
    static Optional<String> version() {
        try (InputStream in = BuildVersion.class.getResourceAsStream(RESOURCE)) {
            if (in == null) {
                return Optional.empty();
            }
            Properties properties = new Properties();
            properties.load(in);
            String v = properties.getProperty("version", "").strip();
            return v.isEmpty() || v.contains("${") ? Optional.empty() : Optional.of(v);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + RESOURCE, e);
        }
    }

    /** @return one line: {@code cnl VERSION}, or what is known when the build left no version */
    @Override
    public String[] getVersion() {
        return new String[] {"cnl " + version().orElse("(version unknown: built without Maven's resource filtering)")};
    }
}
