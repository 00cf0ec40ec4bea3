package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class CsvTableTest {

    @TempDir
    Path dir;

    private CsvTable table(String text) throws IOException {
        Path file = dir.resolve("t.csv");
        Files.writeString(file, text);
        return CsvTable.read(file);
    }

    @Test
    void read_fieldsReachedByName_whateverTheColumnOrder() throws IOException {
        CsvTable a = table("x,y\n1.5,2\n");
        CsvTable b = table("y,x\r\n2,1.5\r\n");
        assertEquals(1.5, a.number(0, "x"));
        assertEquals(1.5, b.number(0, "x"));
        assertEquals(2.0, b.number(0, "y"));
        assertTrue(b.has("y"));
        assertFalse(b.has("z"));
    }

    @Test
    void read_blankLinesSkipped_lineNumbersKept() throws IOException {
        CsvTable t = table("x\n1\n\n3\n\n");
        assertEquals(2, t.size());
        assertEquals(4, t.line(1));
    }

    @Test
    void read_missingFile_namesThePath() {
        Path missing = dir.resolve("none.csv");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> CsvTable.read(missing));
        assertTrue(e.getMessage().contains("does not exist") && e.getMessage().contains("none.csv"), e.getMessage());
    }

    @Test
    void read_emptyFile_saysAHeaderIsExpected() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> table(""));
        assertTrue(e.getMessage().contains("empty"), e.getMessage());
    }

    @Test
    void read_rowWithTooFewFields_namesTheLine() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> table("x,y\n1,2\n3\n"));
        assertEquals("t.csv line 3: expected 2 fields as in the header, got 1", e.getMessage());
    }

    @Test
    void read_repeatedColumn_isRejected() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> table("x,x\n1,2\n"));
        assertTrue(e.getMessage().contains("'x' appears twice"), e.getMessage());
    }

    @Test
    void number_notANumber_namesLineAndColumn() throws IOException {
        CsvTable t = table("x,y\n1,2\n3,abc\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> t.number(1, "y"));
        assertEquals("t.csv line 3, column y: expected a number, got 'abc'", e.getMessage());
    }

    @Test
    void require_missingColumns_listsThem() throws IOException {
        CsvTable t = table("x\n1\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> t.require(List.of("x", "y", "z")));
        assertTrue(e.getMessage().startsWith("t.csv lacks column(s) [y, z]"), e.getMessage());
    }
}
