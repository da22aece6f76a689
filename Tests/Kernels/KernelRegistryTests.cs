using System.Reflection;
using PathTracing.Kernels;

namespace PathTracing.Tests.Kernels;

/// <summary>The registry reads each kernel's attribute from metadata (Wine aborts after reflection sets attribute properties).</summary>
public sealed class KernelRegistryTests
{
    [Fact]
    public void An_attribute_read_from_metadata_is_the_attribute_as_written()
    {
        Assembly[] assemblies = [typeof(KernelRegistry).Assembly, typeof(PathTracing.Assignments.AssignmentsAssembly).Assembly];
        foreach (Type type in assemblies.SelectMany(a => a.GetTypes()).Where(t => t.IsDefined(typeof(KernelAttribute), inherit: false)))
        {
            KernelAttribute written = type.GetCustomAttribute<KernelAttribute>()!;
            KernelAttribute read = KernelRegistry.ReadAttribute(type)!;
            Assert.Equal((written.Name, written.Description, written.Order), (read.Name, read.Description, read.Order));
        }
        Assert.Null(KernelRegistry.ReadAttribute(typeof(KernelRegistryTests)));
    }
}
