package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmStudies;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PlanFileTest {

    @TempDir
    Path dir;

    private Plan read(Path file) throws IOException {
        return PlanFile.read(file, name -> name.equals("sweep") ? ArmStudies.sweepSchema()
                : name.equals("compare") ? ArmStudies.comparisonSchema() : null);
    }

    @Test
    void writeThenRead_givesTheSamePlan() throws IOException {
        Path file = dir.resolve(PlanFile.NAME);
        Plan plan = new Plan(ArmStudies.paperGrid(), new SeedPlan(-3, 7), new ShardSpec(2, 5));
        PlanFile.write(file, plan);
        assertEquals(plan, read(file));
        assertTrue(Files.readString(file).contains("\nneighborhood=0.0,2.0,4.0,6.0,8.0,10.0,12.0,14.0,16.0\n"));
        Plan compare = new Plan(ArmStudies.comparisonGrid().parse(ArmAxes.BEST_NEIGHBORHOOD, "2=4,3=6").build(),
                new SeedPlan(0, 15), ShardSpec.WHOLE);
        PlanFile.write(file, compare);
        assertEquals(compare, read(file));
        assertEquals("compare", PlanFile.study(file));
    }

    @Test
    void anAxisMissingFromTheFile_readsAsItsDefault() throws IOException {
        Path file = dir.resolve(PlanFile.NAME);
        Plan plan = new Plan(TinySweeps.grid(), new SeedPlan(42, 2), ShardSpec.WHOLE);
        PlanFile.write(file, plan);
        Files.writeString(file, Files.readString(file).replace("error_margin=1.0\n", ""));
        assertEquals(plan, read(file));
    }

    @Test
    void malformedFiles_areRefusedSayingWhy() throws IOException {
        Path file = dir.resolve(PlanFile.NAME);
        PlanFile.write(file, new Plan(TinySweeps.grid(), new SeedPlan(42, 2), ShardSpec.WHOLE));
        String text = Files.readString(file);
        Files.writeString(file, text + "colour=red\n");
        assertTrue(assertThrows(IllegalArgumentException.class, () -> read(file)).getMessage()
                .contains("unknown key 'colour'"));
        Files.writeString(file, text.replace("seed_rule=2", "seed_rule=1"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> read(file)).getMessage()
                .contains("seeded by rule 1"));
        Files.writeString(file, text.replace("study=sweep", "study=other"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> read(file)).getMessage()
                .contains("unknown study 'other'"));
        Files.writeString(file, text.replace("joints=2,3", "joints=2,x"));
        assertThrows(IllegalArgumentException.class, () -> read(file));
        Files.writeString(file, text + "joints=4\n");
        assertTrue(assertThrows(IllegalArgumentException.class, () -> read(file)).getMessage().contains("line"));
    }

    @Test
    void difference_namesTheFirstKeyThatDiffers() {
        Plan a = new Plan(TinySweeps.grid(), new SeedPlan(42, 2), ShardSpec.WHOLE);
        Plan b = new Plan(TinySweeps.grid(List.of(2), List.of(0.0, 4.0)), new SeedPlan(42, 5), ShardSpec.WHOLE);
        assertNull(a.difference(a.withEpisodes(9), Set.of(Plan.EPISODES)));
        Plan.Difference d = a.difference(b, Set.of(Plan.EPISODES));
        assertEquals("--joints 2,3 (not 2)", d.describe(a.schema()));
        assertEquals("--episodes 2 (not 5)", a.difference(b, Set.of()).describe(a.schema()));
    }
}
