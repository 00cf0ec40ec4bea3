package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * docs/SPECIFICATION.md says what {@link LearnerOptions} declares: §3's parameter table has a row
 * per declared option with its default, and the learner file's annotated example (§10) shows every
 * option the file holds, the options written only when not their default named as such.
 */
class SpecifiedOptionsTest {

    private static final Path SPECIFICATION = Path.of("docs", "SPECIFICATION.md");

    private static List<LearnerOption<?>> declared() {
        List<LearnerOption<?>> all = new ArrayList<>();
        all.add(LearnerOptions.ERROR_MARGIN);
        all.addAll(LearnerOptions.SCALARS);
        return all;
    }

    @Test
    void theParameterTable_hasARowPerDeclaredOption_withItsDefault() throws IOException {
        String text = Files.readString(SPECIFICATION);
        String table = text.substring(text.indexOf("## 3. Parameters"), text.indexOf("## 4. "));
        for (LearnerOption<?> option : declared()) {
            String row = table.lines().filter(l -> l.startsWith("| `" + option.name())).findFirst()
                    .orElseGet(() -> fail("§3 has no row for " + option.name()));
            String[] cells = row.split("\\|");
            String defaultCell = cells[cells.length - 1];
            String expected = option.defaultValue() == null ? "n + 3" : spelled(option.defaultValue());
            assertTrue(defaultCell.contains(expected), option.name() + ": the default cell '" + defaultCell
                    + "' does not say " + expected);
        }
    }

    @Test
    void theLearnerFilesExample_showsEveryOption_andThoseWrittenOnlyWhenNotTheirDefault() throws IOException {
        String text = Files.readString(SPECIFICATION);
        int start = text.indexOf("A file, annotated");
        String example = text.substring(start, text.indexOf("```", text.indexOf("```", start) + 3));
        String fields = text.substring(text.lastIndexOf("A learner object holds", start), start);
        for (LearnerOption<?> option : LearnerOptions.SCALARS) {
            assertTrue(example.contains("\"" + option.name() + "\""), "the example omits " + option.name());
            if (!option.alwaysWritten()) {
                assertTrue(fields.contains("`" + option.name() + "`"), option.name()
                        + " is written only when not its default, and the field list does not say so");
            }
        }
    }

    private static String spelled(Object value) {
        if (value instanceof Double d && d == Math.rint(d)) {
            return Long.toString(d.longValue());
        }
        return value instanceof Enum<?> e ? "`" + e.name() + "`" : value.toString();
    }
}
