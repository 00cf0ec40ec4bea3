package io.github.cnl.tasks;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import org.junit.jupiter.api.Test;

/** The task packages: the seam below the tasks, the tasks apart from each other, the catalogue above them. */
class TasksArchitectureTest {

    private static final JavaClasses CLASSES = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
            .importPackages("io.github.cnl.tasks");

    @Test
    void taskPackages_formNoCycle() {
        slices().matching("io.github.cnl.tasks.(**)").should().beFreeOfCycles().check(CLASSES);
    }

    @Test
    void seam_knowsNoTask() {
        noClasses().that().resideInAPackage("io.github.cnl.tasks")
                .should().dependOnClassesThat().resideInAnyPackage("io.github.cnl.tasks.arm..",
                        "io.github.cnl.tasks.table..", "io.github.cnl.tasks.catalog..")
                .check(CLASSES);
    }

    @Test
    void tasks_knowNeitherEachOtherNorTheCatalogue() {
        noClasses().that().resideInAPackage("io.github.cnl.tasks.table..")
                .should().dependOnClassesThat().resideInAnyPackage("io.github.cnl.tasks.arm..",
                        "io.github.cnl.tasks.catalog..")
                .check(CLASSES);
        noClasses().that().resideInAPackage("io.github.cnl.tasks.arm..")
                .should().dependOnClassesThat().resideInAnyPackage("io.github.cnl.tasks.table..",
                        "io.github.cnl.tasks.catalog..")
                .check(CLASSES);
    }

    @Test
    void tasks_useNeitherTheExperimentsNorAnOptionalDependency() {
        noClasses().that().resideInAPackage("io.github.cnl.tasks..")
                .should().dependOnClassesThat().resideInAnyPackage("io.github.cnl.experiment..",
                        "org.jfree..", "picocli..", "com.fasterxml.jackson..")
                .check(CLASSES);
    }
}
