package io.github.cnl;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.Architectures.layeredArchitecture;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import org.junit.jupiter.api.Test;

/** The package boundaries the library promises. */
class ArchitectureTest {

    private static final JavaClasses CLASSES = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
            .importPackages("io.github.cnl");

    @Test
    void kernel_dependsOnNothingOfTheLearner() {
        noClasses().that().resideInAPackage("io.github.cnl.amas..")
                .should().dependOnClassesThat().resideInAnyPackage("io.github.cnl.core..", "io.github.cnl.tasks.arm..",
                        "io.github.cnl.experiment..", "io.github.cnl.persist..", "io.github.cnl.studies..", "io.github.cnl.cli..",
                        "io.github.cnl.figures..", "io.github.cnl.reach..")
                .check(CLASSES);
    }

    @Test
    void core_dependsNeitherOnTheArmNorOnTheExperiments() {
        noClasses().that().resideInAPackage("io.github.cnl.core..")
                .should().dependOnClassesThat().resideInAnyPackage("io.github.cnl.tasks..", "io.github.cnl.reach..",
                        "io.github.cnl.experiment..", "io.github.cnl.studies..", "io.github.cnl.cli..", "io.github.cnl.figures..")
                .check(CLASSES);
    }

    @Test
    void libraryPackages_useNoOptionalDependency() {
        noClasses().that().resideInAnyPackage("io.github.cnl.amas..", "io.github.cnl.core..", "io.github.cnl.tasks.arm..")
                .should().dependOnClassesThat().resideInAnyPackage("org.jfree..", "picocli..",
                        "com.fasterxml.jackson..")
                .check(CLASSES);
    }

    @Test
    void tasks_doNotDependOnReaching() {
        noClasses().that().resideInAPackage("io.github.cnl.tasks..")
                .should().dependOnClassesThat().resideInAPackage("io.github.cnl.reach..")
                .check(CLASSES);
    }

    @Test
    void arm_doesNotDependOnTheExperiments() {
        noClasses().that().resideInAPackage("io.github.cnl.tasks.arm..")
                .should().dependOnClassesThat().resideInAnyPackage("io.github.cnl.experiment..", "io.github.cnl.studies..",
                        "io.github.cnl.cli..", "io.github.cnl.figures..")
                .check(CLASSES);
    }

    @Test
    void onlyTheCommandLineAndTheFigures_usePicocliAndJFreeChart() {
        noClasses().that().resideOutsideOfPackages("io.github.cnl.cli..", "io.github.cnl.figures..")
                .should().dependOnClassesThat().resideInAPackage("picocli..")
                .check(CLASSES);
        noClasses().that().resideOutsideOfPackages("io.github.cnl.figures..")
                .should().dependOnClassesThat().resideInAPackage("org.jfree..")
                .check(CLASSES);
    }

    @Test
    void packages_formNoCycle() {
        slices().matching("io.github.cnl.(**)").should().beFreeOfCycles().check(CLASSES);
    }

    @Test
    void eachLayer_staysBelowTheLayersThatUseIt() {
        layeredArchitecture().consideringOnlyDependenciesInLayers()
                .layer("kernel").definedBy("io.github.cnl.amas..")
                .layer("learner").definedBy("io.github.cnl.core..")
                .layer("files").definedBy("io.github.cnl.persist..")
                .layer("tasks").definedBy("io.github.cnl.tasks..")
                .layer("reaching").definedBy("io.github.cnl.reach..")
                .layer("engine").definedBy("io.github.cnl.experiment..")
                .layer("figures").definedBy("io.github.cnl.figures..")
                .layer("studies").definedBy("io.github.cnl.studies..")
                .layer("command line").definedBy("io.github.cnl.cli..")
                .whereLayer("command line").mayNotBeAccessedByAnyLayer()
                .whereLayer("studies").mayOnlyBeAccessedByLayers("command line")
                .whereLayer("figures").mayOnlyBeAccessedByLayers("studies", "command line")
                .whereLayer("engine").mayOnlyBeAccessedByLayers("figures", "studies", "command line")
                .whereLayer("reaching").mayOnlyBeAccessedByLayers("studies", "command line")
                .whereLayer("tasks").mayOnlyBeAccessedByLayers("reaching", "figures", "studies", "command line")
                .whereLayer("files").mayOnlyBeAccessedByLayers("tasks", "reaching", "engine", "figures", "studies",
                        "command line")
                .whereLayer("learner").mayOnlyBeAccessedByLayers("files", "tasks", "reaching", "engine", "figures", "studies",
                        "command line")
                .whereLayer("kernel").mayOnlyBeAccessedByLayers("learner")
                .check(CLASSES);
    }
}
