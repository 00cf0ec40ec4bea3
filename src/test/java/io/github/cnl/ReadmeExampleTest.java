package io.github.cnl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;

/** The README's usage example is the code of {@link ReadmeExample}, and it works. */
class ReadmeExampleTest {

    private static String between(Path file, String start, String end) throws IOException {
        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        int a = -1;
        int b = -1;
        for (int i = 0; i < lines.size(); i++) {
            if (lines.get(i).contains(start) && a < 0) {
                a = i;
            } else if (lines.get(i).contains(end) && a >= 0) {
                b = i;
                break;
            }
        }
        assertTrue(a >= 0 && b > a, file + " has the markers " + start + " and " + end);
        return lines.subList(a + 1, b).stream().map(String::strip).filter(s -> !s.isEmpty())
                .collect(Collectors.joining("\n"));
    }

    @Test
    void readme_showsExactlyTheExampleCode() throws IOException {
        String inReadme = between(Path.of("README.md"), "<!-- example:start -->", "<!-- example:end -->")
                .replace("```java\n", "").replace("\n```", "");
        String inCode = between(Path.of("src/test/java/io/github/cnl/ReadmeExample.java"), "// example:start",
                "// example:end");
        assertEquals(inCode, inReadme, "README.md's example must be ReadmeExample.run()'s code");
    }

    @Test
    void example_learnsTheFunction() {
        double[] r = ReadmeExample.run();
        assertEquals(1.5, r[0], 0.1);
        assertEquals(0.3 + 2 * r[1], r[2], 0.1, "the prediction at the completed vector follows f");
    }
}
