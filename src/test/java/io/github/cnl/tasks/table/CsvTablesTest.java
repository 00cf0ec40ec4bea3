package io.github.cnl.tasks.table;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class CsvTablesTest {

    @TempDir
    Path dir;

    private static DataTable read(String text) throws IOException {
        return CsvTables.read(new StringReader(text), "data.csv");
    }

    private static String refusal(String text) {
        return assertThrows(InvalidTableException.class, () -> read(text)).getMessage();
    }

    @Test
    void aDirectory_isRefusedNamingItsPath() throws IOException {
        Path folder = Files.createDirectories(dir.resolve("folder.csv"));
        IOException e = assertThrows(IOException.class, () -> CsvTables.read(folder));
        assertEquals(folder + ": is a directory, not a file", e.getMessage());
    }

    @Test
    void readsHeaderAndRows_trimmingSpacesAndQuotes() throws IOException {
        DataTable t = read("\uFEFFa, \"b c\" ,c\r\n1, -2.5 ,3e2\r\n\r\n.5,+4,\"-0.25E-1\"\n");
        assertEquals(List.of("a", "b c", "c"), t.columns());
        assertEquals(2, t.rowCount());
        assertArrayEquals(new double[] {1, -2.5, 300}, t.row(0));
        assertArrayEquals(new double[] {0.5, 4, -0.025}, t.row(1));
        assertEquals(1, t.columnIndex("b c"));
        assertEquals(-1, t.columnIndex("d"));
        assertEquals(4, t.value(1, 1));
        assertEquals("data.csv", t.source());
    }

    @Test
    void readsAFile_namingItInMessages() throws IOException {
        Path file = dir.resolve("t.csv");
        Files.writeString(file, "x,y\n1,2\n", StandardCharsets.UTF_8);
        assertEquals(file.toString(), CsvTables.read(file).source());
        Files.writeString(file, "x,y\n1,zz\n", StandardCharsets.UTF_8);
        assertEquals(file + " line 2, column \"y\": \"zz\" is not a number",
                assertThrows(InvalidTableException.class, () -> CsvTables.read(file)).getMessage());
    }

    @Test
    void emptyOrHeaderOnly_isRefused() {
        String empty = "data.csv is empty: a table needs a header line naming its columns, then rows of numbers";
        assertEquals(empty, refusal(""));
        assertEquals(empty, refusal("\n  \n\n"));
        assertEquals("data.csv has a header but no row of numbers", refusal("a,b\n\n"));
    }

    @Test
    void badHeaders_areRefusedWithTheColumn() {
        assertEquals("data.csv line 1: column 2 of the header has no name", refusal("a,,c\n1,2,3\n"));
        assertEquals("data.csv line 2: column 1 of the header has no name", refusal("\n\"\",b\n1,2\n"));
        assertEquals("data.csv line 1: column name \"a\" appears twice in the header (columns 1 and 3)",
                refusal("a,b,a\n1,2,3\n"));
    }

    @Test
    void badCells_areRefusedWithTheLineAndColumn() {
        assertEquals("data.csv line 3: 2 cells, but the header names 3 columns", refusal("a,b,c\n1,2,3\n1,2\n"));
        assertEquals("data.csv line 2: 1 cell, but the header names 2 columns", refusal("a,b\n1\n"));
        assertEquals("data.csv line 2, column \"b\": \"abc\" is not a number", refusal("a,b\n1,abc\n"));
        assertEquals("data.csv line 2, column \"a\": \"0x10\" is not a number", refusal("a,b\n0x10,1\n"));
        assertEquals("data.csv line 2, column \"a\": \"1d\" is not a number", refusal("a,b\n1d,1\n"));
        assertEquals("data.csv line 3, column \"b\": NaN is not a finite number", refusal("a,b\n1,2\n1,NaN\n"));
        assertEquals("data.csv line 2, column \"a\": -Infinity is not a finite number", refusal("a,b\n-Infinity,2\n"));
        assertEquals("data.csv line 2, column \"b\": inf is not a finite number", refusal("a,b\n1,inf\n"));
        assertEquals("data.csv line 2, column \"b\": 1e400 is too large for a double", refusal("a,b\n1,1e400\n"));
        assertEquals("data.csv line 2, column \"b\": the cell is empty; every cell must hold a number",
                refusal("a,b\n1, \n"));
    }

    @Test
    void inMemoryTables_areCheckedAlike() {
        assertEquals("mem line 1: column name \"a\" appears twice in the header (columns 1 and 2)",
                assertThrows(InvalidTableException.class,
                        () -> DataTable.of("mem", List.of("a", "a"), List.of(new double[2]))).getMessage());
        assertEquals("mem row 1, column \"b\": NaN is not a finite number", assertThrows(InvalidTableException.class,
                () -> DataTable.of("mem", List.of("a", "b"), List.of(new double[] {1, Double.NaN}))).getMessage());
        assertEquals("mem has a header but no row of numbers", assertThrows(InvalidTableException.class,
                () -> DataTable.of("mem", List.of("a"), List.of())).getMessage());
        double[] row = {1, 2};
        DataTable t = DataTable.of("mem", List.of("a", "b"), List.of(row));
        row[0] = 9;
        t.row(0)[1] = 9;
        assertArrayEquals(new double[] {1, 2}, t.row(0));
    }

    @Test
    void format_readsBackToTheSameBits() throws IOException {
        DataTable t = DataTable.of("t", List.of("a", "b"), List.of(new double[] {0.1, -1e-300},
                new double[] {Math.PI, 12345678901234567.0}, new double[] {-0.0, Double.MIN_VALUE}));
        String text = CsvTables.format(t);
        assertEquals("a,b\n", text.substring(0, 4));
        DataTable back = CsvTables.read(new StringReader(text), "back");
        assertEquals(t.columns(), back.columns());
        for (int i = 0; i < t.rowCount(); i++) {
            assertArrayEquals(t.row(i), back.row(i));
        }
    }

    @Test
    void predictions_repeatTheInputsByName_thenOneColumnPerOutput() {
        DataTable query = DataTable.of("q", List.of("extra", "y", "x"), List.of(new double[] {7, 2, 1},
                new double[] {8, 4, 3}));
        TableTask task = TableTask.schema(TableColumns.parse("x,y", "sum,diff"), RowOrder.SHUFFLED);
        DataTable p = task.predictions(query, in -> new double[] {in[0] + in[1], in[0] - in[1]});
        assertEquals(List.of("x", "y", "sum", "diff"), p.columns());
        assertArrayEquals(new double[] {1, 2, 3, -1}, p.row(0));
        assertArrayEquals(new double[] {3, 4, 7, -1}, p.row(1));
        assertEquals("q has no column \"y\" (an input); its columns are x", assertThrows(InvalidTableException.class,
                () -> task.predictions(DataTable.of("q", List.of("x"), List.of(new double[] {1})), in -> in))
                .getMessage());
        assertEquals("model must return 2 outputs, got 1 values", assertThrows(IllegalArgumentException.class,
                () -> task.predictions(query, in -> new double[] {1})).getMessage());
        assertArrayEquals(new double[] {4, 2}, TableTask.of(TableColumns.parse("x", "sum,diff"),
                DataTable.of("t", List.of("x", "sum", "diff"), List.of(new double[] {0, 1, 5}, new double[] {0, 5, 3})))
                .trainingSpans());
    }
}
