package io.github.cnl.persist;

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
import org.apache.commons.math3.stat.regression.MillerUpdatingRegression;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Without jackson-core on the class path every entry point says which artifact to add. */
class MissingJacksonTest {

    @TempDir
    Path dir;

    private static URL where(Class<?> c) {
        return c.getProtectionDomain().getCodeSource().getLocation();
    }

    @Test
    @SuppressWarnings("unchecked")
    void everyEntryPoint_withoutJackson_throwsIllegalStateNamingTheArtifact() throws Exception {
        URL[] path = {where(LearnerFile.class), where(NoJacksonProbe.class), where(ContextLearner.class),
            where(MillerUpdatingRegression.class)};
        try (URLClassLoader loader = new URLClassLoader(path, ClassLoader.getPlatformClassLoader())) {
            assertThrows(ClassNotFoundException.class,
                    () -> Class.forName("com.fasterxml.jackson.core.JsonFactory", false, loader));
            Files.writeString(dir.resolve("a.json"), "{}");
            Function<Path, List<String>> probe = (Function<Path, List<String>>) loader
                    .loadClass(NoJacksonProbe.class.getName()).getConstructor().newInstance();
            List<String> outcomes = probe.apply(dir);
            assertEquals(5, outcomes.size());
            for (String outcome : outcomes) {
                assertTrue(outcome.startsWith("java.lang.IllegalStateException: saving and loading learners needs "
                        + "com.fasterxml.jackson.core:jackson-core:" + JacksonCheck.VERSION
                        + " (or another 2.x) on the class path"), outcome);
            }
        }
        assertEquals("{}", Files.readString(dir.resolve("a.json")), "the failed save left the file alone");
    }

    @Test
    void versionNamed_isThePomsJacksonVersion() throws Exception {
        String pom = Files.readString(Path.of("pom.xml"));
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("<jackson\\.version>([^<]+)</jackson\\.version>")
                .matcher(pom);
        assertTrue(m.find(), "the pom names jackson.version");
        assertEquals(m.group(1), JacksonCheck.VERSION);
    }
}
