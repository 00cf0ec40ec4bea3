package io.github.cnl;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * One word per concept in the code: "neighborhood" is spelt one way in identifiers (the British
 * spelling stays in prose, options' aliases and messages), and no two top-level types of the main
 * code share a simple name.
 */
class IdentifierSpellingTest {

    private static final Path SOURCES = Path.of("src/main/java");
    private static final Pattern PROSE_AND_TEXT = Pattern.compile(
            "/\\*[\\s\\S]*?\\*/|//[^\\n]*|\"(?:\\\\.|[^\"\\\\])*\"|'(?:\\\\.|[^'\\\\])*'");
    private static final Pattern BRITISH = Pattern.compile("\\b\\w*[Nn]eighbour\\w*\\b");

    /** {@return the identifiers of the source with the British spelling, its comments and strings aside} */
    static List<String> britishIdentifiers(String source) {
        String code = PROSE_AND_TEXT.matcher(source).replaceAll(" ");
        List<String> found = new ArrayList<>();
        Matcher m = BRITISH.matcher(code);
        while (m.find()) {
            found.add(m.group());
        }
        return found;
    }

    private static List<Path> sources() throws IOException {
        try (Stream<Path> files = Files.walk(SOURCES)) {
            return files.filter(p -> p.toString().endsWith(".java") && !p.endsWith("package-info.java")).sorted()
                    .toList();
        }
    }

    @Test
    void identifiers_spellNeighborhoodOneWay() throws IOException {
        TreeSet<String> found = new TreeSet<>();
        for (Path p : sources()) {
            britishIdentifiers(Files.readString(p)).forEach(id -> found.add(SOURCES.relativize(p) + ": " + id));
        }
        assertEquals(new TreeSet<>(), found);
    }

    @Test
    void theCheck_findsCodeButNotProseOrText() {
        assertEquals(List.of("neighbours"), britishIdentifiers("/** the neighbours */ int neighbours = 1; // neighbour\n"
                + "String s = \"neighbourhood\";"));
    }

    @Test
    void topLevelTypes_haveDistinctSimpleNames() throws IOException {
        Map<String, List<String>> byName = new HashMap<>();
        for (Path p : sources()) {
            byName.computeIfAbsent(p.getFileName().toString(), k -> new ArrayList<>())
                    .add(SOURCES.relativize(p).toString());
        }
        TreeSet<String> twice = new TreeSet<>();
        byName.forEach((name, paths) -> {
            if (paths.size() > 1) {
                twice.add(name + " " + paths);
            }
        });
        assertEquals(new TreeSet<>(), twice);
    }
}
