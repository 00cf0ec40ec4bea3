package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SweepCellsTest {

    @TempDir
    Path dir;

    @Test
    void of_groupsByParameters_andSortsNumerically() throws IOException {
        Path file = dir.resolve("episodes.csv");
        Files.writeString(file, "episode,mean_error,joints,precision\n"
                + "0,1.0,10,0.03\n" + "0,5.0,2,0.03\n" + "1,2.0,10,0.03\n" + "2,3.0,10,0.03\n" + "3,4.0,10,0.03\n");
        List<SweepCells.Cell> cells = SweepCells.of(CsvTable.read(file));

        assertEquals(2, cells.size());
        assertEquals(2.0, cells.get(0).parameters().get("joints"), "2 joints sorts before 10");
        assertEquals(1, cells.get(0).episodes());
        assertEquals(0.0, cells.get(0).std("mean_error"), "one episode has std 0");
        SweepCells.Cell ten = cells.get(1);
        assertEquals(4, ten.episodes());
        assertEquals(2.5, ten.mean("mean_error"), 1e-15);
        // sample variance of 1, 2, 3, 4: (2.25 + 0.25 + 0.25 + 2.25) / 3 = 5 / 3
        assertEquals(Math.sqrt(5.0 / 3.0), ten.std("mean_error"), 1e-15);
    }

    @Test
    void matches_numbersWithinRoundOff_wordsExactly() throws IOException {
        Path file = dir.resolve("episodes.csv");
        Files.writeString(file, "precision,goals,mean_error\n0.03,area,0.1\n");
        SweepCells.Cell cell = SweepCells.of(CsvTable.read(file)).get(0);
        assertTrue(cell.matches("precision", 0.01 * 3));
        assertTrue(!cell.matches("precision", 0.031));
        assertTrue(cell.matches("goals", "area"));
        assertTrue(!cell.matches("goals", "radius"));
        assertTrue(!cell.matches("joints", 3.0), "a column the file lacks matches nothing");
    }
}
