package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.cnl.studies.ArmStudies;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SummaryCsvTest {

    @TempDir
    Path dir;

    @Test
    void header_isCellColumnsEpisodesThenMeanAndStdOfEachMetric() {
        assertEquals("joints,arm_length,precision,neighborhood,error_margin,endogenous_weight,train,exploit,goals,"
                + "episodes,mean_error_mean,mean_error_std,median_error_mean,median_error_std,std_error_mean,"
                + "std_error_std,p95_error_mean,p95_error_std,solved_1mm_mean,solved_1mm_std,solved_5mm_mean,"
                + "solved_5mm_std,median_error_m_mean,median_error_m_std,p95_error_m_mean,p95_error_m_std,contexts_mean,contexts_std,endogenous_kept_mean,endogenous_kept_std,"
                + "endogenous_proposed_mean,endogenous_proposed_std,mean_neighborhood_mean,mean_neighborhood_std,"
                + "created_mean,created_std,destroyed_mean,destroyed_std,extensions_mean,extensions_std,good_mean,"
                + "good_std,bad_mean,bad_std,failed_fits_mean,failed_fits_std,learning_s_mean,learning_s_std,"
                + "exploitation_s_mean,exploitation_s_std", String.join(",", SummaryCsv.columns(ArmStudies.sweepSchema())));
    }

    @Test
    void write_oneLinePerCell() throws IOException {
        Path file = dir.resolve("summary.csv");
        Cell cell = TinySweeps.grid().cells().get(0);
        Cell other = TinySweeps.grid().cells().get(1);
        new SummaryCsv().write(ArmStudies.sweepSchema(), List.of(TinySweeps.row(cell, 0, 1, 0.02),
                TinySweeps.row(other, 0, 2, 0.5), TinySweeps.row(cell, 1, 3, 0.04)), file);
        List<String> lines = Files.readAllLines(file);
        assertEquals(3, lines.size());
        String[] f = lines.get(1).split(",");
        assertEquals(SummaryCsv.columns(ArmStudies.sweepSchema()).size(), f.length);
        assertEquals("2", f[9]);
        assertEquals(0.03, Double.parseDouble(f[10]), 1e-15);
        assertEquals("", f[18], "solved_1mm is not measured on the planar arm: its summary is empty too");
    }
}
